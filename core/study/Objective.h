#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/model/ObjectiveSpec.h"
#include "core/model/Project.h"
#include "core/sim/ScenarioResult.h"

namespace tmsarch {

// The performance objective of docs/method.md#objective, over the
// architectures compared:
//   j = sum_k (+-) w_k * V_k,j / R_k
// V_k,j the weighted sum (Scenario::weight) of term k's scenario quantity
// over the objective scenarios, R_k the term's fixed reference or the
// largest V_k over the architectures (the paper's Eq. 9 is energy/max +
// t_heat/max); a higher-is-better term is subtracted. How scenarios enter:
//  * The objective scenarios are the objective's own list, else the
//    project's dynamic scenarios (the paper's 30-minute winter test); a
//    project with no dynamic scenario uses all its scenarios instead.
//  * A cabin that never reaches comfort counts as the scenario's duration
//    (t_heat), likewise a target never reached (the reach times).
//  * A quantity a successful run has no value for (no visited mode gave the
//    component a target, a compressor that never ran) adds nothing.
//  * An architecture with a failed objective scenario (or not simulated) has
//    no objective and is left out of the maxima and of the Pareto front.
//  * A term whose reference is zero contributes 0.
struct ObjectiveTerms {
  double energy_kWh = 0;       // E_j, whatever the objective (the report and Eq. 9 show it)
  double tHeat_s = 0;          // t_heat,j
  int notReached = 0;          // objective scenarios in which comfort was not reached
  std::vector<double> values;  // V_k,j, one per term of the objective
};

struct ObjectiveDefinition {
  ObjectiveSpec spec = paperEq9Objective();
  std::vector<std::string> scenarios;  // names of the objective scenarios
  double maxEnergy_kWh = 0;
  double maxTHeat_s = 0;
  std::vector<double> references;  // R_k as used, one per term
  std::string note;                // objectiveNote of the project: why Eq. 9 without a stated objective
};

// The objective of a project and its scenarios; the maxima are filled by
// performanceObjectives.
ObjectiveDefinition objectiveDefinition(const Project& project, const ObjectiveSpec& spec);
ObjectiveDefinition objectiveDefinition(const Project& project);

// Terms of one architecture; nullopt when an objective scenario is missing
// or failed. `results` is in project scenario order (matched by name).
std::optional<ObjectiveTerms> objectiveTerms(const Project& project, const ObjectiveDefinition& definition,
                                             const std::vector<ScenarioResult>& results);

// Names of the objective scenarios of a project (see above).
// The objective's formula with each term's sign: "energy_kWh/max +
// t_heat_s/max - mean_cop/max" (a higher-is-better term is subtracted).
std::string signedObjectiveFormula(const ObjectiveSpec& spec);

std::vector<std::string> objectiveScenarios(const Project& project);
std::vector<std::string> objectiveScenarios(const Project& project, const ObjectiveSpec& spec);

// The objective over every architecture with terms; fills the maxima and
// references of `definition` and returns one objective per input (nullopt
// stays nullopt).
std::vector<std::optional<double>> performanceObjectives(const std::vector<std::optional<ObjectiveTerms>>& terms,
                                                         ObjectiveDefinition& definition);

}  // namespace tmsarch
