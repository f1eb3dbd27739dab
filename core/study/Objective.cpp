#include "core/study/Objective.h"

#include <algorithm>

#include "core/study/ScenarioQuantities.h"

namespace tmsarch {

std::vector<std::string> objectiveScenarios(const Project& project, const ObjectiveSpec& spec) {
  if (!spec.scenarios.empty()) return spec.scenarios;
  std::vector<std::string> names;
  for (const Scenario& s : project.scenarios)
    if (s.kind == Scenario::Kind::Dynamic) names.push_back(s.name);
  if (names.empty())
    for (const Scenario& s : project.scenarios) names.push_back(s.name);
  return names;
}

std::vector<std::string> objectiveScenarios(const Project& project) {
  return objectiveScenarios(project, objectiveOf(project));
}

ObjectiveDefinition objectiveDefinition(const Project& project, const ObjectiveSpec& spec) {
  ObjectiveDefinition d;
  d.spec = spec;
  d.scenarios = objectiveScenarios(project, spec);
  return d;
}

ObjectiveDefinition objectiveDefinition(const Project& project) {
  ObjectiveDefinition d = objectiveDefinition(project, objectiveOf(project));
  d.note = objectiveNote(project);
  return d;
}

std::optional<ObjectiveTerms> objectiveTerms(const Project& project, const ObjectiveDefinition& definition,
                                             const std::vector<ScenarioResult>& results) {
  ObjectiveTerms terms;
  terms.values.assign(definition.spec.terms.size(), 0.0);
  for (const std::string& name : definition.scenarios) {
    const Scenario* scenario = project.findScenario(name);
    auto it = std::find_if(results.begin(), results.end(), [&](const ScenarioResult& r) { return r.scenario == name; });
    if (!scenario || it == results.end() || !it->ok) return std::nullopt;
    terms.energy_kWh += scenario->weight * it->energy_kWh;
    if (it->tHeat_s) {
      terms.tHeat_s += scenario->weight * *it->tHeat_s;
    } else {
      terms.tHeat_s += scenario->weight * scenario->duration_s;
      ++terms.notReached;
    }
    for (std::size_t k = 0; k < definition.spec.terms.size(); ++k) {
      const ScenarioQuantity* q = findScenarioQuantity(definition.spec.terms[k].metric);
      if (!q) continue;  // the validator refuses unknown metrics before a study starts
      if (const std::optional<double> v = q->value(*scenario, *it)) terms.values[k] += scenario->weight * *v;
    }
  }
  return terms;
}

std::vector<std::optional<double>> performanceObjectives(const std::vector<std::optional<ObjectiveTerms>>& terms,
                                                         ObjectiveDefinition& definition) {
  const std::vector<ObjectiveTerm>& spec = definition.spec.terms;
  definition.maxEnergy_kWh = 0;
  definition.maxTHeat_s = 0;
  std::vector<double> maxima(spec.size(), 0.0);
  for (const auto& t : terms) {
    if (!t) continue;
    definition.maxEnergy_kWh = std::max(definition.maxEnergy_kWh, t->energy_kWh);
    definition.maxTHeat_s = std::max(definition.maxTHeat_s, t->tHeat_s);
    for (std::size_t k = 0; k < spec.size() && k < t->values.size(); ++k) maxima[k] = std::max(maxima[k], t->values[k]);
  }
  definition.references.resize(spec.size());
  std::vector<double> signs(spec.size(), 1.0);
  for (std::size_t k = 0; k < spec.size(); ++k) {
    definition.references[k] = spec[k].reference.value_or(maxima[k]);
    const ScenarioQuantity* q = findScenarioQuantity(spec[k].metric);
    if (q && q->sense(Project{}, Scenario{}) == MetricSense::Maximise) signs[k] = -1.0;
  }
  std::vector<std::optional<double>> objectives(terms.size());
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (!terms[i]) continue;
    double j = 0;
    for (std::size_t k = 0; k < spec.size() && k < terms[i]->values.size(); ++k)
      if (definition.references[k] > 0) j += signs[k] * spec[k].weight * terms[i]->values[k] / definition.references[k];
    objectives[i] = j;
  }
  return objectives;
}

std::string signedObjectiveFormula(const ObjectiveSpec& spec) {
  return objectiveFormula(spec, [](const std::string& metric) {
    static const Project kNone;
    static const Scenario kAny;
    const ScenarioQuantity* q = findScenarioQuantity(metric);
    return q && q->fixedSense && q->sense(kNone, kAny) == MetricSense::Maximise;
  });
}

}  // namespace tmsarch
