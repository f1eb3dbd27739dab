#include "core/valves/ArchitectureComplexity.h"

#include "core/valves/MultiwayValves.h"

namespace tmsarch {

JunctionPieces junctionPieces(int degree) {
  if (degree < 3) return {};
  return JunctionPieces{(degree - 2) % 2, (degree - 2) / 2};
}

Complexity architectureComplexity(const Project& project, const Architecture& arch) {
  Complexity c;
  std::vector<int> degree(arch.nodes.size(), 0);
  for (const ArchLine& line : arch.lines) {
    if (line.a >= 0 && line.a < static_cast<int>(degree.size())) ++degree[line.a];
    if (line.b >= 0 && line.b < static_cast<int>(degree.size())) ++degree[line.b];
    if (line.valve) ++c.valves;
    c.totalLineLength_m += line.length_m;
  }
  c.lines = static_cast<int>(arch.lines.size());
  for (std::size_t n = 0; n < arch.nodes.size(); ++n) {
    if (arch.nodes[n].kind != ArchNode::Kind::Junction) continue;
    const JunctionPieces pieces = junctionPieces(degree[n]);
    c.tJunctions += pieces.tees;
    c.crossJunctions += pieces.crosses;
  }
  c.factor = c.valves + c.tJunctions + c.crossJunctions;

  const MultiwayConsolidation merged = consolidateMultiwayValves(project, arch);
  c.threeWayValves = merged.threeWay;
  c.fourWayValves = merged.fourWay;
  c.inlineValvesAfterMerge = merged.inlineAfterMerge;
  c.multiwayFactor = merged.inlineAfterMerge + c.tJunctions + c.crossJunctions;
  return c;
}

}  // namespace tmsarch
