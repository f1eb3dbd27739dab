#include "core/hydraulics/LineFlows.h"

#include <cmath>
#include <exception>

#include "core/model/Diagnostic.h"
#include "core/model/Units.h"
#include "core/plant/PlantBuilder.h"

namespace tmsarch {

std::vector<double> lineFlowsOf(const Architecture& arch, const PlantNetwork& plant, const HydraulicSolution& h) {
  std::vector<double> flows(arch.lines.size(), 0.0);
  std::vector<char> seen(arch.lines.size(), 0);
  for (std::size_t e = 0; e < plant.elements.size() && e < h.flow_m3_per_s.size(); ++e) {
    const PlantElement& el = plant.elements[e];
    // The line element (not its valve) starts at a line end, so its `from`
    // node tells which end of the architecture line the flow leaves.
    if (el.kind != ElementKind::Line || el.archLine < 0 || el.archLine >= static_cast<int>(flows.size()) ||
        seen[el.archLine])
      continue;
    const ArchLine& line = arch.lines[el.archLine];
    const int fromNode =
        el.from >= 0 && el.from < static_cast<int>(plant.nodes.size()) ? plant.nodes[el.from].archNode : -1;
    const double sign = (line.a != line.b && fromNode == line.b) ? -1.0 : 1.0;
    const double flow = toLitresPerMinute(sign * h.flow_m3_per_s[e]);
    flows[el.archLine] = std::abs(flow) < 1e-9 ? 0.0 : flow;  // no "-0" for a closed line
    seen[el.archLine] = 1;
  }
  return flows;
}

LineFlows lineFlowsInMode(const Project& project, const Architecture& arch, int modeIndex) {
  LineFlows out;
  try {
    const PlantNetwork plant = buildPlant(project, arch);
    if (modeIndex < 0 || modeIndex >= static_cast<int>(plant.modes.size())) {
      out.error = "mode index " + std::to_string(modeIndex) + " is not a mode of the architecture";
      return out;
    }
    const HydraulicSolution h = solveHydraulics(project, plant, modeIndex);
    if (!h.converged) {
      out.error = "hydraulics did not converge: " + h.error;
      return out;
    }
    out.flow_Lpm = lineFlowsOf(arch, plant, h);
    out.ok = true;
  } catch (const InputError& e) {
    out.error = formatDiagnostics(e.diagnostics());
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace tmsarch
