#include "core/sim/GroupFlows.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/model/Units.h"

namespace tmsarch {

std::vector<GroupFlow> groupFlows(const Project& project, const PlantNetwork& plant, int plantModeIndex,
                                  const HydraulicSolution& h) {
  const PlantMode& pm = plant.modes.at(plantModeIndex);
  int groups = 0;
  for (int g : pm.groupOfComponent) groups = std::max(groups, g + 1);
  std::vector<GroupFlow> out(groups);
  std::vector<double> served(groups, std::numeric_limits<double>::infinity());
  for (std::size_t e = 0; e < plant.elements.size(); ++e) {
    const PlantElement& el = plant.elements[e];
    if (el.kind != ElementKind::Component) continue;
    const int g = el.component < static_cast<int>(pm.groupOfComponent.size()) ? pm.groupOfComponent[el.component] : -1;
    if (g < 0) continue;
    out[g].components.push_back(project.components[el.component].id);
    served[g] = std::min(served[g], toLitresPerMinute(std::abs(h.flow_m3_per_s.at(e))));
  }
  for (int e : pm.activePumps) {
    const int c = plant.elements[e].component;
    const int g = c < static_cast<int>(pm.groupOfComponent.size()) ? pm.groupOfComponent[c] : -1;
    if (g < 0) continue;
    out[g].pump = project.components[c].id;
    out[g].pumpFlow_Lpm = toLitresPerMinute(std::abs(h.flow_m3_per_s.at(e)));
  }
  for (int g = 0; g < groups; ++g) {
    std::sort(out[g].components.begin(), out[g].components.end());
    out[g].servedFlow_Lpm = std::isfinite(served[g]) ? served[g] : 0.0;
    out[g].waste_Lpm = std::max(0.0, out[g].pumpFlow_Lpm - out[g].servedFlow_Lpm);
  }
  return out;
}

}  // namespace tmsarch
