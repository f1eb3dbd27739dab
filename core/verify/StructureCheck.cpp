#include "core/verify/StructureCheck.h"

#include <algorithm>

#include "core/verify/VerifyText.h"

namespace tmsarch {
namespace {

// The junction-piece counting of docs/method.md#plant, written here again so the verifier does not rely on the
// code it checks: a degree-d junction (d >= 3) is floor((d-2)/2) crosses and
// (d-2) mod 2 Ts.
void checkComplexity(const Architecture& arch, const std::vector<int>& degree, std::vector<VerificationIssue>& issues) {
  int valves = 0, tees = 0, crosses = 0;
  for (const ArchLine& line : arch.lines) valves += line.valve ? 1 : 0;
  for (std::size_t n = 0; n < arch.nodes.size(); ++n) {
    if (arch.nodes[n].kind != ArchNode::Kind::Junction || degree[n] < 3) continue;
    tees += (degree[n] - 2) % 2;
    crosses += (degree[n] - 2) / 2;
  }
  const Complexity& c = arch.complexity;
  if (c.valves != valves || c.tJunctions != tees || c.crossJunctions != crosses || c.factor != valves + tees + crosses)
    issues.push_back({0, "stored complexity (valves " + std::to_string(c.valves) + ", T " +
                             std::to_string(c.tJunctions) + ", cross " + std::to_string(c.crossJunctions) +
                             ", factor " + std::to_string(c.factor) + ") differs from the graph's (valves " +
                             std::to_string(valves) + ", T " + std::to_string(tees) + ", cross " +
                             std::to_string(crosses) + ", factor " + std::to_string(valves + tees + crosses) + ")"});
}

}  // namespace

bool checkStructure(const Project& project, const Architecture& arch, const std::vector<ModeAnalysis>& analyses,
                    std::vector<VerificationIssue>& issues) {
  bool buildable = true;
  const int nodeCount = static_cast<int>(arch.nodes.size());
  const int lineCount = static_cast<int>(arch.lines.size());
  const int componentCount = static_cast<int>(project.components.size());
  std::vector<int> nodeOfComponent(componentCount, -1);
  for (int n = 0; n < nodeCount; ++n) {
    const ArchNode& node = arch.nodes[n];
    if (node.kind != ArchNode::Kind::Component) continue;
    if (node.component < 0 || node.component >= componentCount) {
      issues.push_back({0, "node " + std::to_string(n) + " refers to an unknown component"});
      buildable = false;
    } else if (nodeOfComponent[node.component] >= 0) {
      issues.push_back({0, "component " + project.components[node.component].id + " appears twice"});
      buildable = false;
    } else {
      nodeOfComponent[node.component] = n;
    }
  }
  std::vector<int> degree(nodeCount, 0);
  for (int l = 0; l < lineCount; ++l) {
    const ArchLine& line = arch.lines[l];
    if (line.a < 0 || line.a >= nodeCount || line.b < 0 || line.b >= nodeCount) {
      issues.push_back({0, "line " + std::to_string(l) + " joins a node that does not exist"});
      buildable = false;
      continue;
    }
    ++degree[line.a];
    ++degree[line.b];
    if (line.a == line.b) issues.push_back({0, "line " + std::to_string(l) + " joins a node to itself"});
  }
  for (int n = 0; n < nodeCount; ++n) {
    const ArchNode& node = arch.nodes[n];
    if (node.kind != ArchNode::Kind::Component || node.component < 0 || node.component >= componentCount) continue;
    if (degree[n] != 2) {
      issues.push_back({0, "component " + project.components[node.component].id + " has degree " +
                               std::to_string(degree[n]) + ", must be 2 (one line per port)"});
      buildable = false;
    }
  }
  if (!buildable) return false;
  for (int l = 0; l < lineCount; ++l) {
    const ArchLine& line = arch.lines[l];
    if (line.a == line.b && arch.nodes[line.a].kind == ArchNode::Kind::Component) buildable = false;
  }
  checkComplexity(arch, degree, issues);

  if (arch.modes.size() != project.modes.size()) {
    issues.push_back({0, "the architecture routes " + std::to_string(arch.modes.size()) + " modes, the project has " +
                             std::to_string(project.modes.size())});
    return false;
  }
  for (std::size_t m = 0; m < arch.modes.size(); ++m) {
    const ModeRouting& routing = arch.modes[m];
    const int mode = project.modes[m].number;
    if (routing.mode != mode) {
      issues.push_back({mode, "routing is for mode " + std::to_string(routing.mode) + " where the project has mode " +
                                  std::to_string(mode)});
      return false;
    }
    const ModeAnalysis& analysis = analyses[m];
    for (const Group& group : analysis.groups)
      for (int c : group.components)
        if (nodeOfComponent[c] < 0)
          issues.push_back({mode, "component " + project.components[c].id + " of group " +
                                      groupText(project, group.components) + " is not in the architecture"});
    if (routing.groups.size() != analysis.groups.size())
      issues.push_back({mode, "routing has " + std::to_string(routing.groups.size()) + " groups, the mode has " +
                                  std::to_string(analysis.groups.size())});
    std::vector<char> preserved(lineCount, 0);
    for (std::size_t g = 0; g < routing.groups.size(); ++g) {
      const GroupRouting& group = routing.groups[g];
      if (g < analysis.groups.size()) {
        if (group.components != analysis.groups[g].components)
          issues.push_back({mode, "routing group " + std::to_string(g + 1) + " is " +
                                      groupText(project, group.components) + ", the mode's is " +
                                      groupText(project, analysis.groups[g].components)});
        else if (group.pump != analysis.groups[g].drivingPump)
          issues.push_back({mode, "group " + groupText(project, group.components) + " runs pump " +
                                      componentText(project, group.pump) + ", its driving pump is " +
                                      componentText(project, analysis.groups[g].drivingPump)});
      }
      for (int l : group.lines) {
        if (l < 0 || l >= lineCount) {
          issues.push_back({mode, "group " + groupText(project, group.components) + " preserves line " +
                                      std::to_string(l) + ", which does not exist"});
          continue;
        }
        preserved[l] = 1;
      }
    }
    for (int l : routing.closedValves) {
      if (l < 0 || l >= lineCount) {
        issues.push_back({mode, "closed valve on line " + std::to_string(l) + ", which does not exist"});
      } else if (!arch.lines[l].valve) {
        issues.push_back({mode, "line " + std::to_string(l) + " is closed but has no valve"});
      } else if (preserved[l]) {
        issues.push_back({mode, "valve on line " + std::to_string(l) +
                                    " is closed but the line is on a group's "
                                    "preserved loop"});
      }
    }
  }
  return buildable;
}

}  // namespace tmsarch
