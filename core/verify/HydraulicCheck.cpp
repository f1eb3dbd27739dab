#include "core/verify/HydraulicCheck.h"

#include <cmath>
#include <cstdio>

#include "core/hydraulics/HydraulicSolver.h"
#include "core/model/Units.h"
#include "core/verify/VerifyText.h"

namespace tmsarch {
namespace {

std::string litresPerMinute(double q_m3s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g L/min", toLitresPerMinute(q_m3s));
  return text;
}

}  // namespace

void checkHydraulics(const Project& project, const PlantNetwork& plant, int modeIndex, const ModeAnalysis& analysis,
                     const VerificationOptions& options, std::vector<VerificationIssue>& issues) {
  const int number = project.modes[modeIndex].number;
  const HydraulicSolution solution = solveHydraulics(project, plant, modeIndex);
  if (!solution.converged) {
    issues.push_back({number, "hydraulic solve failed: " + solution.error});
    return;
  }
  for (std::size_t e = 0; e < plant.elements.size(); ++e) {
    const PlantElement& el = plant.elements[e];
    if (el.kind != ElementKind::Component || el.component < 0) continue;
    const double q = e < solution.flow_m3_per_s.size() ? solution.flow_m3_per_s[e] : 0.0;
    const int group = analysis.groupOf[el.component];
    if (group >= 0 && toLitresPerMinute(std::abs(q)) < options.minGroupFlow_Lpm)
      issues.push_back({number, componentText(project, el.component) + " of group " +
                                    groupText(project, analysis.groups[group].components) + " carries no flow (" +
                                    litresPerMinute(q) + ")"});
    if (group < 0 && toLitresPerMinute(std::abs(q)) > options.maxIdleFlow_Lpm)
      issues.push_back({number, componentText(project, el.component) + " (idle) carries " + litresPerMinute(q)});
  }
}

}  // namespace tmsarch
