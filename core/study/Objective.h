#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/model/Project.h"
#include "core/sim/ScenarioResult.h"

namespace tmsarch {

// The performance objective of docs/method.md#metrics:
//   j = E_j / max_k E_k + t_heat,j / max_k t_heat,k
// over the architectures compared. How scenarios enter it:
//  * The objective scenarios are the project's dynamic scenarios (the
//    paper's 30-minute winter test); a project with no dynamic scenario uses
//    all its scenarios instead.
//  * E_j is the weighted sum (Scenario::weight) of the total energy (Eq. 6,
//    kWh) over the objective scenarios; t_heat,j is the weighted sum of the
//    times to comfort (Eqs. 7-8, s) over the same scenarios.
//  * A cabin that never reaches comfort counts as the scenario's duration:
//    the whole test was spent heating, so it ranks behind every architecture
//    that got there in time.
//  * An architecture with a failed objective scenario (or not simulated) has
//    no objective and is left out of the maxima and of the Pareto front.
//  * A term whose maximum is zero (no energy, or comfort at t = 0 for all)
//    contributes 0.
struct ObjectiveTerms {
  double energy_kWh = 0;  // E_j
  double tHeat_s = 0;     // t_heat,j
  int notReached = 0;     // objective scenarios in which comfort was not reached
};

struct ObjectiveDefinition {
  std::vector<std::string> scenarios;  // names of the objective scenarios
  double maxEnergy_kWh = 0;
  double maxTHeat_s = 0;
};

// Terms of one architecture; nullopt when an objective scenario is missing
// or failed. `results` is in project scenario order (matched by name).
std::optional<ObjectiveTerms> objectiveTerms(const Project& project, const ObjectiveDefinition& definition,
                                             const std::vector<ScenarioResult>& results);

// Names of the objective scenarios of a project (see above).
std::vector<std::string> objectiveScenarios(const Project& project);

// Eq. 9 over every architecture with terms; fills the maxima of
// `definition` and returns one objective per input (nullopt stays nullopt).
std::vector<std::optional<double>> performanceObjectives(const std::vector<std::optional<ObjectiveTerms>>& terms,
                                                         ObjectiveDefinition& definition);

}  // namespace tmsarch
