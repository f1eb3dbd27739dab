#include "core/study/StudyMetrics.h"

#include <array>

#include "core/study/Pareto.h"

namespace tmsarch {
namespace {

struct MetricInfo {
  StudyMetric metric;
  std::string_view key;
  std::string_view label;
  std::string_view unit;
};

constexpr std::array<MetricInfo, 7> kMetrics = {{
    {StudyMetric::ComplexityFactor, "complexity_factor", "complexity factor", ""},
    {StudyMetric::MultiwayFactor, "multiway_factor", "complexity factor (multi-way valves)", ""},
    {StudyMetric::Valves, "valves", "in-line valves", ""},
    {StudyMetric::Objective, "objective", "performance objective", ""},
    {StudyMetric::WeightedEnergy, "weighted_energy", "weighted energy, all scenarios", "kWh"},
    {StudyMetric::WeightedHeatTime, "weighted_t_heat", "weighted time to comfort", "s"},
    {StudyMetric::WeightedBatteryRise, "weighted_battery_rise", "weighted battery rise", "K"},
}};

const MetricInfo& info(StudyMetric metric) {
  for (const MetricInfo& m : kMetrics)
    if (m.metric == metric) return m;
  return kMetrics[0];
}

// Weighted sum of one scenario metric over every scenario; unset when any
// scenario failed or is missing.
template <typename Get>
std::optional<double> weightedSum(const Project& project, const ArchitectureResult& result, Get get) {
  if (!result.verified || result.scenarios.size() != project.scenarios.size()) return std::nullopt;
  double sum = 0;
  for (std::size_t i = 0; i < project.scenarios.size(); ++i) {
    if (!result.scenarios[i].ok) return std::nullopt;
    sum += project.scenarios[i].weight * get(result.scenarios[i]);
  }
  return sum;
}

}  // namespace

std::string_view metricKey(StudyMetric metric) {
  return info(metric).key;
}
std::string_view metricLabel(StudyMetric metric) {
  return info(metric).label;
}
std::string_view metricUnit(StudyMetric metric) {
  return info(metric).unit;
}

std::optional<StudyMetric> metricFromKey(std::string_view key) {
  for (const MetricInfo& m : kMetrics)
    if (m.key == key) return m.metric;
  return std::nullopt;
}

const std::vector<StudyMetric>& allMetrics() {
  static const std::vector<StudyMetric> list = [] {
    std::vector<StudyMetric> out;
    for (const MetricInfo& m : kMetrics) out.push_back(m.metric);
    return out;
  }();
  return list;
}

std::optional<double> metricValue(const Project& project, const ArchitectureResult& result, StudyMetric metric) {
  const Complexity& c = result.arch.complexity;
  switch (metric) {
    case StudyMetric::ComplexityFactor: return c.factor;
    case StudyMetric::MultiwayFactor: return c.multiwayFactor;
    case StudyMetric::Valves: return c.valves;
    case StudyMetric::Objective: return result.objective;
    case StudyMetric::WeightedEnergy:
      return weightedSum(project, result, [](const ScenarioResult& r) { return r.energy_kWh; });
    case StudyMetric::WeightedHeatTime:
      if (!result.objective) return std::nullopt;
      return result.terms.tHeat_s;
    case StudyMetric::WeightedBatteryRise:
      return weightedSum(project, result, [](const ScenarioResult& r) { return r.batteryRise_K; });
  }
  return std::nullopt;
}

std::vector<bool> paretoFrontOver(const Project& project, const std::vector<ArchitectureResult>& results, StudyMetric x,
                                  StudyMetric y) {
  std::vector<ObjectivePoint> points;
  points.reserve(results.size());
  for (const ArchitectureResult& r : results) {
    // An architecture that was not verified has a complexity but no
    // performance; it is not a design candidate on any axis pair.
    if (!r.verified) {
      points.push_back({});
      continue;
    }
    points.push_back({metricValue(project, r, x), metricValue(project, r, y)});
  }
  return paretoFront(points);
}

}  // namespace tmsarch
