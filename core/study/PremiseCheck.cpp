#include "core/study/PremiseCheck.h"

#include <algorithm>
#include <cstdio>

#include "core/study/Objective.h"

namespace tmsarch {
namespace {

std::string fixed(double v, int decimals) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

bool startsWith(const std::string& text, std::string_view prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

std::string warningFor(const TargetTally& t, const ObjectiveSpec& spec) {
  const std::string what(serviceComponentWords(t.component));
  return "in " + t.scenario + " the " + what + " ends outside its target in " + std::to_string(t.missed()) + " of " +
         std::to_string(t.compared) + " architectures (up to " + fixed(t.worstFinalDistance_K, 1) +
         " K from it at the end, up to " + fixed(t.worstDeficit_Kh, 3) + " K·h outside it), and the objective (" +
         (spec.preset.empty() ? std::string("custom") : spec.preset) + ": " + signedObjectiveFormula(spec) +
         ") does not count it: an architecture can rank well by leaving the " + what + " outside its target";
}

}  // namespace

bool objectiveCounts(const ObjectiveSpec& spec, ServiceComponent component) {
  const std::string prefix = std::string(serviceComponentKey(component)) + "_";
  return std::any_of(spec.terms.begin(), spec.terms.end(), [&](const ObjectiveTerm& t) {
    return startsWith(t.metric, prefix) || (component == ServiceComponent::Cabin && t.metric == "t_heat_s");
  });
}

PremiseCheck checkPremise(const Project&, const StudyResult& study) {
  PremiseCheck out;
  const ObjectiveSpec& spec = study.objective.spec;
  for (const std::string& name : study.objective.scenarios) {
    for (ServiceComponent c : kServiceComponents) {
      TargetTally tally;
      tally.scenario = name;
      tally.component = c;
      tally.counted = objectiveCounts(spec, c);
      for (const ArchitectureResult& a : study.architectures) {
        if (!a.objective) continue;
        auto run = std::find_if(a.scenarios.begin(), a.scenarios.end(),
                                [&](const ScenarioResult& r) { return r.scenario == name; });
        if (run == a.scenarios.end() || !run->ok) continue;
        const ComponentService& s = run->service.of(c);
        if (!s.applies) continue;
        ++tally.compared;
        if (s.finalDistance_K <= 0) ++tally.met;
        tally.worstFinalDistance_K = std::max(tally.worstFinalDistance_K, s.finalDistance_K);
        tally.worstDeficit_Kh = std::max(tally.worstDeficit_Kh, s.deficit_Kh);
      }
      if (tally.compared == 0) continue;
      if (tally.missed() > 0 && !tally.counted) out.warnings.push_back(warningFor(tally, spec));
      out.targets.push_back(std::move(tally));
    }
  }
  return out;
}

std::string tallyLine(const TargetTally& t) {
  return t.scenario + ": " + std::string(serviceComponentWords(t.component)) + " in its target at the end in " +
         std::to_string(t.met) + " of " + std::to_string(t.compared) +
         (t.counted ? " (counted by the objective)" : " (not counted by the objective)");
}

}  // namespace tmsarch
