#include "core/study/Objective.h"

#include <algorithm>

namespace tmsarch {

std::vector<std::string> objectiveScenarios(const Project& project) {
  std::vector<std::string> names;
  for (const Scenario& s : project.scenarios)
    if (s.kind == Scenario::Kind::Dynamic) names.push_back(s.name);
  if (names.empty())
    for (const Scenario& s : project.scenarios) names.push_back(s.name);
  return names;
}

std::optional<ObjectiveTerms> objectiveTerms(const Project& project, const ObjectiveDefinition& definition,
                                             const std::vector<ScenarioResult>& results) {
  ObjectiveTerms terms;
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
  }
  return terms;
}

std::vector<std::optional<double>> performanceObjectives(const std::vector<std::optional<ObjectiveTerms>>& terms,
                                                         ObjectiveDefinition& definition) {
  definition.maxEnergy_kWh = 0;
  definition.maxTHeat_s = 0;
  for (const auto& t : terms) {
    if (!t) continue;
    definition.maxEnergy_kWh = std::max(definition.maxEnergy_kWh, t->energy_kWh);
    definition.maxTHeat_s = std::max(definition.maxTHeat_s, t->tHeat_s);
  }
  std::vector<std::optional<double>> objectives(terms.size());
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (!terms[i]) continue;
    double j = 0;
    if (definition.maxEnergy_kWh > 0) j += terms[i]->energy_kWh / definition.maxEnergy_kWh;
    if (definition.maxTHeat_s > 0) j += terms[i]->tHeat_s / definition.maxTHeat_s;
    objectives[i] = j;
  }
  return objectives;
}

}  // namespace tmsarch
