#include "core/report/StudyCharts.h"

#include <algorithm>

#include "core/report/SvgChart.h"

namespace tmsarch {
namespace {

std::vector<const ArchitectureResult*> simulated(const StudyResult& study) {
  std::vector<const ArchitectureResult*> out;
  for (const ArchitectureResult& r : study.architectures)
    if (r.verified) out.push_back(&r);
  return out;
}

std::vector<std::string> labels(const std::vector<const ArchitectureResult*>& archs) {
  std::vector<std::string> out;
  for (const ArchitectureResult* r : archs) out.push_back(shortArchLabel(r->arch.id));
  return out;
}

const Mode* modeOf(const Project& project, int number) {
  int index = project.modeIndex(number);
  return index < 0 ? nullptr : &project.modes[index];
}

std::vector<std::size_t> fixedScenarios(const Project& project, Season season) {
  std::vector<std::size_t> out;
  for (std::size_t s = 0; s < project.scenarios.size(); ++s) {
    const Scenario& sc = project.scenarios[s];
    const Mode* mode = sc.kind == Scenario::Kind::Fixed ? modeOf(project, sc.mode) : nullptr;
    if (mode && mode->conditions.season == season) out.push_back(s);
  }
  return out;
}

std::vector<std::size_t> dynamicScenarios(const Project& project) {
  std::vector<std::size_t> out;
  for (std::size_t s = 0; s < project.scenarios.size(); ++s)
    if (project.scenarios[s].kind == Scenario::Kind::Dynamic) out.push_back(s);
  return out;
}

std::optional<double> scenarioValue(const ArchitectureResult& r, std::size_t s, double (*get)(const ScenarioResult&)) {
  if (s >= r.scenarios.size() || !r.scenarios[s].ok) return std::nullopt;
  return get(r.scenarios[s]);
}

std::string seasonName(Season season) {
  switch (season) {
    case Season::Winter: return "winter";
    case Season::Summer: return "summer";
    case Season::Charging: return "charging";
  }
  return "";
}

// One series per scenario, one value per simulated architecture.
std::string perScenarioChart(const Project& project, const StudyResult& study,
                             const std::vector<std::size_t>& scenarios, const std::string& title,
                             const std::string& yLabel, double (*get)(const ScenarioResult&),
                             CategoryChart::Style style) {
  auto archs = simulated(study);
  CategoryChart chart;
  chart.title = title;
  chart.xLabel = "architecture";
  chart.yLabel = yLabel;
  chart.categories = labels(archs);
  chart.style = style;
  for (std::size_t s : scenarios) {
    const Scenario& sc = project.scenarios[s];
    CategorySeries series;
    series.name = sc.kind == Scenario::Kind::Fixed ? "mode " + std::to_string(sc.mode) : sc.name;
    for (const ArchitectureResult* r : archs) series.values.push_back(scenarioValue(*r, s, get));
    chart.series.push_back(std::move(series));
  }
  return renderCategoryChart(chart);
}

}  // namespace

std::string shortArchLabel(const std::string& id) {
  return id.rfind("arch-", 0) == 0 ? id.substr(5) : id;
}

std::string complexityChartSvg(const StudyResult& study) {
  CategoryChart chart;
  chart.title = "Complexity of each architecture";
  chart.xLabel = "architecture";
  chart.yLabel = "count";
  chart.style = CategoryChart::Style::StackedBars;
  CategorySeries valves{"in-line valves", {}, "#d62728"}, tees{"T-junctions", {}, "#1f77b4"},
      crosses{"cross-junctions", {}, "#2ca02c"};
  for (const ArchitectureResult& r : study.architectures) {
    chart.categories.push_back(shortArchLabel(r.arch.id));
    valves.values.push_back(r.arch.complexity.valves);
    tees.values.push_back(r.arch.complexity.tJunctions);
    crosses.values.push_back(r.arch.complexity.crossJunctions);
  }
  chart.series = {valves, tees, crosses};
  return renderCategoryChart(chart);
}

std::string discoveryChartSvg(const StudyResult& study) {
  XYChart chart;
  chart.title = "Discovery curve";
  chart.xLabel = study.settings.exhaustive ? "states explored" : "sequences explored";
  chart.yLabel = "unique architectures";
  chart.xFromZero = chart.yFromZero = true;
  XYSeries series{"unique architectures", {}, "#1f77b4", false, true, false, 3};
  for (const DiscoveryPoint& p : study.enumeration.discovery)
    series.points.push_back({static_cast<double>(p.explored), static_cast<double>(p.unique), ""});
  chart.series.push_back(series);
  return renderXYChart(chart);
}

bool hasFixedTests(const Project& project, Season season) {
  return !fixedScenarios(project, season).empty();
}
bool hasDynamicTests(const Project& project) {
  return !dynamicScenarios(project).empty();
}

std::string fixedTestChartSvg(const Project& project, const StudyResult& study, Season season, FixedMetric metric) {
  const std::string when = " (fixed-mode tests, " + seasonName(season) + ")";
  switch (metric) {
    case FixedMetric::CabinChange:
      return perScenarioChart(
          project, study, fixedScenarios(project, season), "Cabin temperature change" + when, "delta T cabin [K]",
          [](const ScenarioResult& r) { return r.deltaT_cabin_K; }, CategoryChart::Style::Markers);
    case FixedMetric::BatteryRise:
      return perScenarioChart(
          project, study, fixedScenarios(project, season), "Battery temperature rise" + when,
          "max T battery - T battery(0) [K]", [](const ScenarioResult& r) { return r.batteryRise_K; },
          CategoryChart::Style::Markers);
    case FixedMetric::BatteryChange:
      return perScenarioChart(
          project, study, fixedScenarios(project, season), "Battery temperature change" + when, "delta T battery [K]",
          [](const ScenarioResult& r) { return r.deltaT_battery_K; }, CategoryChart::Style::Markers);
    case FixedMetric::Energy:
      return perScenarioChart(
          project, study, fixedScenarios(project, season), "Energy per mode" + when, "compressor + pump energy [kWh]",
          [](const ScenarioResult& r) { return r.energy_kWh; }, CategoryChart::Style::Markers);
  }
  return {};
}

std::string dynamicEnergyChartSvg(const Project& project, const StudyResult& study) {
  return perScenarioChart(
      project, study, dynamicScenarios(project), "Dynamic test: total energy", "energy [kWh]",
      [](const ScenarioResult& r) { return r.energy_kWh; }, CategoryChart::Style::GroupedBars);
}

std::string dynamicComfortChartSvg(const Project& project, const StudyResult& study) {
  auto archs = simulated(study);
  CategoryChart chart;
  chart.title = "Dynamic test: time to cabin comfort";
  chart.xLabel = "architecture";
  chart.yLabel = "t heat [s]";
  chart.categories = labels(archs);
  // One of the two series has a value per architecture, so stacking draws
  // a single full-width bar: coloured when reached, grey at the test
  // duration when not.
  chart.style =
      dynamicScenarios(project).size() == 1 ? CategoryChart::Style::StackedBars : CategoryChart::Style::GroupedBars;
  std::size_t colour = 0;
  for (std::size_t s : dynamicScenarios(project)) {
    const Scenario& sc = project.scenarios[s];
    CategorySeries reached{sc.name, {}, paletteColor(colour++)};
    CategorySeries missed{sc.name + ": not reached", {}, "#bbbbbb"};
    for (const ArchitectureResult* r : archs) {
      const bool ok = s < r->scenarios.size() && r->scenarios[s].ok;
      const bool hit = ok && r->scenarios[s].tHeat_s.has_value();
      reached.values.push_back(hit ? std::optional<double>(*r->scenarios[s].tHeat_s) : std::nullopt);
      missed.values.push_back(ok && !hit ? std::optional<double>(sc.duration_s) : std::nullopt);
    }
    chart.series.push_back(reached);
    chart.series.push_back(missed);
  }
  return renderCategoryChart(chart);
}

std::string paretoChartSvg(const StudyResult& study) {
  XYChart chart;
  chart.title = "Complexity and performance: Pareto front";
  chart.xLabel = "complexity factor (valves + T- + cross-junctions)";
  chart.yLabel = "performance objective j (lower is better)";
  XYSeries others{"architectures", {}, "#8c8c8c", true, false, false, 4};
  XYSeries front{"Pareto front", {}, "#2ca02c", true, false, true, 6};
  for (const ArchitectureResult& r : study.architectures) {
    if (!r.objective) continue;
    XYPoint p{static_cast<double>(r.arch.complexity.factor), *r.objective, ""};
    if (r.pareto) {
      p.label = shortArchLabel(r.arch.id);
      front.points.push_back(p);
    } else {
      others.points.push_back(p);
    }
  }
  std::sort(front.points.begin(), front.points.end(),
            [](const XYPoint& a, const XYPoint& b) { return a.x != b.x ? a.x < b.x : a.y > b.y; });
  chart.series = {others, front};
  return renderXYChart(chart);
}

}  // namespace tmsarch
