#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/model/Progress.h"
#include "core/model/Project.h"
#include "core/plant/PlantNetwork.h"
#include "core/sim/ScenarioResult.h"
#include "core/study/Objective.h"

namespace tmsarch {

// The project's tunable quantities that act on one architecture
// (docs/method.md#tuning): a pump's head in a mode only where that pump
// drives a group of the mode in this plant; a supply setpoint always.
// Indices into Project::tuning.quantities, in the project's order.
std::vector<std::size_t> applicableQuantities(const Project& project, const PlantNetwork& plant);

// The project and plant an architecture runs with at the values `x` (one per
// applicable quantity): setpoints in the control parameters, pump heads as
// the plant mode's head fractions.
void applyTunedValues(const std::vector<std::size_t>& quantities, const std::vector<double>& x, Project& project,
                      PlantNetwork& plant);

// What tuning one architecture found.
struct ArchitectureTuning {
  std::vector<std::string> labels;  // the quantities tuned (tunableLabel)
  std::vector<double> nominal;      // the values the nominal study ran with
  std::vector<double> tuned;        // the best values found (the nominal ones when nothing beat them)
  double nominalObjective = 0;      // with the study's fixed references
  double tunedObjective = 0;        // <= nominalObjective
  ObjectiveTerms tunedTerms;        // V_k at the tuned values
  int evaluations = 0;              // points whose objective was known, the nominal included
  int simulatedEvaluations = 0;     // of them, simulated by the tuning (the nominal is the study's)
  std::string stop;                 // why the optimiser stopped
  std::string error;                // why it was not tuned (then tuned = nominal)
};

// The objective of docs/method.md#objective with the references R_k fixed to
// those `definition` holds (the nominal study's), so that one
// architecture's tuning moves no other's score.
std::optional<double> fixedReferenceObjective(const ObjectiveDefinition& definition,
                                              const std::optional<ObjectiveTerms>& terms);

// Simulates the objective scenarios at the values x (one per applicable
// quantity). Must not throw: it is called from inside the optimiser.
using TuningEvaluation = std::function<std::vector<ScenarioResult>(const std::vector<double>& x)>;

struct TuningProblem {
  const Project* project = nullptr;
  const ObjectiveDefinition* definition = nullptr;  // the nominal study's, references filled
  std::vector<std::size_t> quantities;              // applicableQuantities
  std::vector<ScenarioResult> nominalRuns;          // the study's objective runs of the architecture
  int budget = 1;                                   // evaluations, the nominal included
  const CancelFlag* cancel = nullptr;               // set: no further point is evaluated
};

struct TuningRun {
  ArchitectureTuning outcome;
  std::vector<ScenarioResult> evaluations;  // the simulated runs, point after point, metrics only
};

// Minimises the fixed-reference objective over the quantities from their
// nominal values with BOBYQA (BoundedMinimizer), within the budget. The
// study's nominal point is the first incumbent, so the result is never
// worse than it. `evaluate` is called once per new point, in an order that
// depends only on the values returned, so a run can be replayed from its
// recorded evaluations (replayTuning).
TuningRun tuneArchitecture(const TuningProblem& problem, const TuningEvaluation& evaluate);

// The same run from recorded evaluations (tuneArchitecture's `evaluations`):
// what another process or an interrupted run simulated, without simulating.
// nullopt when the record does not fit this problem.
std::optional<ArchitectureTuning> replayTuning(const TuningProblem& problem,
                                               const std::vector<ScenarioResult>& evaluations);

}  // namespace tmsarch
