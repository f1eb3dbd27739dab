#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "core/model/Project.h"
#include "core/study/Study.h"

namespace tmsarch {

// Quantities an axis of the Pareto chart can show; every one is minimised.
// The weighted sums add Scenario::weight x metric over the scenarios that
// have the metric (a market weighting of climates and cycles).
enum class StudyMetric {
  ComplexityFactor,     // valves + T- + cross-junctions (docs/method.md#plant)
  MultiwayFactor,       // the same with multi-way valves counted once
  Valves,               // in-line valves
  Objective,            // Eq. 9 (Objective.h)
  WeightedEnergy,       // sum of weight x energy over all scenarios, kWh
  WeightedHeatTime,     // t_heat,j of Eq. 9: weighted over the objective scenarios, s
  WeightedBatteryRise,  // sum of weight x battery rise over all scenarios, K
};

std::string_view metricKey(StudyMetric metric);    // "complexity_factor"
std::string_view metricLabel(StudyMetric metric);  // "complexity factor"
std::string_view metricUnit(StudyMetric metric);   // "", "kWh", "s", "K"
std::optional<StudyMetric> metricFromKey(std::string_view key);
const std::vector<StudyMetric>& allMetrics();

// Unset when the architecture has no value (not verified, a scenario that
// enters the metric failed). Comfort not reached counts as the duration.
std::optional<double> metricValue(const Project& project, const ArchitectureResult& result, StudyMetric metric);

// Front over two chosen metrics (both minimised), one flag per architecture.
std::vector<bool> paretoFrontOver(const Project& project, const std::vector<ArchitectureResult>& results, StudyMetric x,
                                  StudyMetric y);

}  // namespace tmsarch
