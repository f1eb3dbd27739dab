#include "core/study/Tuning.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "core/study/BoundedMinimizer.h"

namespace tmsarch {
namespace {

// The plant mode and the position in its driving pumps that a pump_head
// quantity acts on; nullopt when that pump does not drive a group there.
std::optional<std::pair<std::size_t, std::size_t>> pumpSlot(const Project& project, const PlantNetwork& plant,
                                                            const TunableQuantity& q) {
  const int modeIndex = project.modeIndex(q.mode);
  const int component = project.componentIndex(q.pump);
  if (modeIndex < 0 || component < 0 || static_cast<std::size_t>(modeIndex) >= plant.modes.size()) return std::nullopt;
  const PlantMode& mode = plant.modes[static_cast<std::size_t>(modeIndex)];
  for (std::size_t i = 0; i < mode.activePumps.size(); ++i)
    if (plant.elements.at(static_cast<std::size_t>(mode.activePumps[i])).component == component)
      return std::make_pair(static_cast<std::size_t>(modeIndex), i);
  return std::nullopt;
}

TuningRun runTuning(const TuningProblem& problem, const TuningEvaluation& evaluate) {
  const Project& project = *problem.project;
  const ObjectiveDefinition& definition = *problem.definition;
  TuningRun run;
  ArchitectureTuning& out = run.outcome;
  std::vector<double> lower, upper, start;
  for (std::size_t index : problem.quantities) {
    const TunableQuantity& q = project.tuning.quantities.at(index);
    out.labels.push_back(tunableLabel(q));
    out.nominal.push_back(studiedValue(project, q));
    lower.push_back(q.lower);
    upper.push_back(q.upper);
    start.push_back(nominalValue(project, q));
  }
  out.tuned = out.nominal;
  const std::optional<ObjectiveTerms> nominalTerms = objectiveTerms(project, definition, problem.nominalRuns);
  const std::optional<double> nominal = fixedReferenceObjective(definition, nominalTerms);
  if (!nominal) {
    out.error = "no nominal objective (an objective scenario failed)";
    return run;
  }
  out.nominalObjective = out.tunedObjective = *nominal;
  out.tunedTerms = *nominalTerms;
  out.evaluations = 1;
  if (problem.quantities.empty()) {
    out.error = "no declared quantity acts on this architecture";
    return run;
  }
  // A point whose simulation failed counts as clearly worse than the
  // nominal, so that the optimiser moves away from it; it never becomes the
  // incumbent.
  const double failed = *nominal + 1.0 + std::abs(*nominal);
  std::map<std::vector<double>, double> known{{out.nominal, *nominal}};
  auto valueAt = [&](const std::vector<double>& x) -> std::optional<double> {
    if (auto it = known.find(x); it != known.end()) return it->second;
    if (out.evaluations >= problem.budget || cancelled(problem.cancel)) return std::nullopt;
    std::vector<ScenarioResult> runs = evaluate(x);
    ++out.evaluations;
    ++out.simulatedEvaluations;
    const std::optional<ObjectiveTerms> terms = objectiveTerms(project, definition, runs);
    const std::optional<double> j = fixedReferenceObjective(definition, terms);
    known[x] = j ? *j : failed;
    // Strictly better only: of equal values the nominal stays.
    if (j && *j < out.tunedObjective) {
      out.tunedObjective = *j;
      out.tuned = x;
      out.tunedTerms = *terms;
    }
    for (ScenarioResult& r : runs) {
      r.series = {};
      run.evaluations.push_back(std::move(r));
    }
    return known[x];
  };
  // The nominal point first: the study's runs when the optimiser starts
  // where the study ran, a simulation otherwise.
  valueAt(start);
  if (out.evaluations < problem.budget)
    out.stop = minimizeWithinBounds(valueAt, lower, upper, start).stop;
  else
    out.stop = "budget spent";
  return run;
}

}  // namespace

std::vector<std::size_t> applicableQuantities(const Project& project, const PlantNetwork& plant) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < project.tuning.quantities.size(); ++i) {
    const TunableQuantity& q = project.tuning.quantities[i];
    if (q.kind != TunableKind::PumpHead || pumpSlot(project, plant, q)) out.push_back(i);
  }
  return out;
}

void applyTunedValues(const std::vector<std::size_t>& quantities, const std::vector<double>& x, Project& project,
                      PlantNetwork& plant) {
  for (std::size_t k = 0; k < quantities.size() && k < x.size(); ++k) {
    const TunableQuantity q = project.tuning.quantities.at(quantities[k]);
    switch (q.kind) {
      case TunableKind::PumpHead:
        if (const auto slot = pumpSlot(project, plant, q)) {
          PlantMode& mode = plant.modes[slot->first];
          mode.pumpHeadFraction.resize(mode.activePumps.size(), 1.0);
          mode.pumpHeadFraction[slot->second] = x[k];
        }
        break;
      case TunableKind::BatteryHeatSupply: project.parameters.control.battery_heat_supply_C = x[k]; break;
      case TunableKind::BatteryCoolSupply: project.parameters.control.battery_cool_supply_C = x[k]; break;
    }
  }
}

std::optional<double> fixedReferenceObjective(const ObjectiveDefinition& definition,
                                              const std::optional<ObjectiveTerms>& terms) {
  if (!terms) return std::nullopt;
  ObjectiveDefinition fixed = definition;
  for (std::size_t k = 0; k < fixed.spec.terms.size(); ++k)
    fixed.spec.terms[k].reference = k < definition.references.size() ? definition.references[k] : 0.0;
  return performanceObjectives({terms}, fixed).front();
}

TuningRun tuneArchitecture(const TuningProblem& problem, const TuningEvaluation& evaluate) {
  return runTuning(problem, evaluate);
}

std::optional<ArchitectureTuning> replayTuning(const TuningProblem& problem,
                                               const std::vector<ScenarioResult>& evaluations) {
  const std::vector<std::string>& scenarios = problem.definition->scenarios;
  if (scenarios.empty() || evaluations.size() % scenarios.size() != 0) return std::nullopt;
  // No exception may cross the optimiser (C code): a record that parts
  // ways with the problem answers "failed" and is refused at the end.
  std::size_t next = 0;
  bool mismatch = false;
  TuningEvaluation recorded = [&](const std::vector<double>&) {
    if (next + scenarios.size() > evaluations.size()) {
      mismatch = true;
      return std::vector<ScenarioResult>{};
    }
    std::vector<ScenarioResult> runs(evaluations.begin() + static_cast<std::ptrdiff_t>(next),
                                     evaluations.begin() + static_cast<std::ptrdiff_t>(next + scenarios.size()));
    next += scenarios.size();
    for (std::size_t s = 0; s < scenarios.size(); ++s) mismatch = mismatch || runs[s].scenario != scenarios[s];
    return runs;
  };
  TuningProblem offline = problem;
  offline.cancel = nullptr;
  TuningRun run = runTuning(offline, recorded);
  if (mismatch || next != evaluations.size()) return std::nullopt;
  return run.outcome;
}

}  // namespace tmsarch
