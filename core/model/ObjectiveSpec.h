#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tmsarch {

// One term of the performance objective (docs/method.md#objective): a
// scenario quantity with a better direction (its key, e.g. "energy_kWh" or
// "battery_deficit_Kh"), summed over the objective's scenarios with the
// scenario weights, divided by a reference and weighted.
struct ObjectiveTerm {
  std::string metric;
  double weight = 1;
  // Divides the term: unset, the largest value over the architectures
  // compared (the paper's Eq. 9); set, this fixed value in the metric's unit.
  std::optional<double> reference;
  bool operator==(const ObjectiveTerm&) const = default;
};

// The objective a project ranks its architectures by. A lower-is-better
// term adds weight x value / reference, a higher-is-better one subtracts it.
struct ObjectiveSpec {
  std::string preset;  // the preset it was taken from ("paper-eq9", "equal-service"), empty when custom
  std::vector<ObjectiveTerm> terms;
  std::vector<std::string> scenarios;  // empty: the dynamic scenarios (all scenarios when there are none)
  bool operator==(const ObjectiveSpec&) const = default;
};

inline constexpr std::string_view kPaperEq9Preset = "paper-eq9";
inline constexpr std::string_view kEqualServicePreset = "equal-service";

// The paper's Eq. 9: energy / max + t_heat / max.
ObjectiveSpec paperEq9Objective();
// Eq. 9 plus the pack's deficit to its modes' targets, normalised alike, so
// that an architecture cannot score by leaving the pack cold
// (docs/method.md#objective).
ObjectiveSpec equalServiceObjective();
std::optional<ObjectiveSpec> objectivePreset(std::string_view name);
const std::vector<std::string_view>& objectivePresetNames();
// "energy/max + t_heat/max", from the terms. `subtracted` says which terms
// the objective subtracts (higher-is-better metrics: a direction core/study
// knows, see signedObjectiveFormula); without it every term is added.
std::string objectiveFormula(const ObjectiveSpec& spec, bool (*subtracted)(const std::string& metric) = nullptr);

}  // namespace tmsarch
