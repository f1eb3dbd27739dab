#include "core/report/ExplanationReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/report/FixedDecimals.h"
#include "core/report/SankeyChart.h"
#include "core/report/StudyCharts.h"
#include "core/report/SvgChart.h"
#include "core/study/ModeSequences.h"
#include "core/study/TextJoin.h"

namespace tmsarch {
namespace {

int verifiedCount(const StudyResult& study) {
  int n = 0;
  for (const ArchitectureResult& r : study.architectures) n += r.verified;
  return n;
}

// Min, median and max of the values, "-" each when there are none.
std::vector<std::string> range(std::vector<double> values, int decimals) {
  if (values.empty()) return {"-", "-", "-"};
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  const double median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return {fixedDecimals(values.front(), decimals), fixedDecimals(median, decimals),
          fixedDecimals(values.back(), decimals)};
}

}  // namespace

ReportTable modeSequencesTable(const StudyResult& study) {
  ReportTable t;
  t.header = {"scenario", "mode sequence", "architectures", "share", "examples"};
  t.columnWeights = {1.6, 1.8, 1, 0.8, 3};
  const int verified = verifiedCount(study);
  for (const SequenceCount& s : modeSequenceDistribution(study)) {
    std::string examples;
    for (std::size_t i = 0; i < s.architectures.size() && i < 4; ++i) appendItem(examples, ", ", s.architectures[i]);
    if (s.architectures.size() > 4) examples += ", ...";
    t.rows.push_back({s.scenario, sequenceText(s.sequence), std::to_string(s.count),
                      verified ? fixedDecimals(100.0 * s.count / verified, 0) + " %" : "-", examples});
  }
  return t;
}

std::string wasteEnergyChartSvg(const Project& project, const StudyResult& study, int mode) {
  int scenario = -1;
  for (std::size_t s = 0; s < project.scenarios.size() && scenario < 0; ++s)
    if (project.scenarios[s].kind == Scenario::Kind::Fixed && project.scenarios[s].mode == mode)
      scenario = static_cast<int>(s);
  if (scenario < 0) return "";
  XYChart chart;
  chart.title =
      "Coolant waste and energy, mode " + std::to_string(mode) + " (" + project.scenarios[scenario].name + ")";
  chart.xLabel = "coolant waste in mode " + std::to_string(mode) + " [L/min]";
  chart.yLabel = "energy [kWh]";
  chart.xFromZero = true;
  XYSeries others{"architectures", {}, "#8c8c8c", true, false, false, 4};
  XYSeries front{"Pareto architectures", {}, "#2ca02c", true, false, false, 6};
  for (const ArchitectureResult& r : study.architectures) {
    if (!r.verified || scenario >= static_cast<int>(r.scenarios.size())) continue;
    const ScenarioResult& run = r.scenarios[scenario];
    if (!run.ok) continue;
    const ModeMetrics* metrics = nullptr;
    for (const ModeMetrics& m : run.modes)
      if (m.mode == mode) metrics = &m;
    if (!metrics) continue;
    XYPoint p{metrics->waste_Lpm, run.energy_kWh, r.pareto ? shortArchLabel(r.arch.id) : ""};
    (r.pareto ? front : others).points.push_back(p);
  }
  chart.series = {others, front};
  return renderXYChart(chart);
}

std::string energyBreakdownSvg(const ScenarioResult& run, const std::string& title) {
  const EnergyBreakdown& b = run.breakdown;
  SankeyChart chart;
  chart.title = title;
  chart.centreLabel = "coolant, refrigerant and masses";
  // A flow of the wrong sign belongs on the other side: radiators that
  // reject heat send it to ambient, a cabin being cooled gives heat up.
  auto place = [&](const std::string& in, const std::string& out, double value, const std::string& color) {
    if (value > 0) chart.inputs.push_back({in, value, color});
    if (value < 0) chart.outputs.push_back({out, -value, color});
  };
  place("compressor", "", b.compressor_kWh, "#d62728");
  place("pumps", "", b.pumps_kWh, "#9467bd");
  place("heaters", "", b.heaters_kWh, "#ff7f0e");
  place("ambient via radiators", "rejected by radiators", b.fromAmbient_kWh, "#17becf");
  place("drivetrain loss", "", b.drivetrainLoss_kWh, "#8c564b");
  place("battery Joule heat", "", b.batteryJoule_kWh, "#bcbd22");
  place("from cabin", "to cabin", -b.toCabin_kWh, "#1f77b4");
  place("from battery", "to battery", -b.toBattery_kWh, "#2ca02c");
  place("from ambient", "lost to ambient", -b.ambientLoss_kWh, "#7f7f7f");
  double in = 0, out = 0;
  for (const SankeyFlow& f : chart.inputs) in += f.value;
  for (const SankeyFlow& f : chart.outputs) out += f.value;
  place("released by the masses", "stored in the masses", out - in, "#c7c7c7");
  return renderSankeyChart(chart);
}

ReportTable modeMetricsTable(const ScenarioResult& run) {
  ReportTable t;
  t.header = {"mode",     "time [s]", "waste [L/min]", "to cabin [kWh]",   "to battery [kWh]",
              "mean COP", "T_c [C]",  "T_e [C]",       "compressor on [s]"};
  for (const ModeMetrics& m : run.modes) {
    const bool ran = m.compressorRunning_s > 0;
    t.rows.push_back({std::to_string(m.mode), fixedDecimals(m.duration_s, 0), fixedDecimals(m.waste_Lpm, 1),
                      fixedDecimals(m.cabinHeat_kWh, 3), fixedDecimals(m.batteryHeat_kWh, 3),
                      ran ? fixedDecimals(m.meanCop, 2) : "-", ran ? fixedDecimals(m.meanCondensing_C, 1) : "-",
                      ran ? fixedDecimals(m.meanEvaporating_C, 1) : "-", fixedDecimals(m.compressorRunning_s, 0)});
  }
  return t;
}

ReportTable groupFlowsTable(const ScenarioResult& run) {
  ReportTable t;
  t.header = {"mode", "group components", "pump", "pump flow [L/min]", "served flow [L/min]", "waste [L/min]"};
  t.columnWeights = {0.6, 3, 1, 1.2, 1.2, 1.1};
  for (const ModeMetrics& m : run.modes)
    for (const GroupFlow& g : m.groups) {
      std::string components;
      for (const std::string& c : g.components) appendItem(components, ", ", c);
      t.rows.push_back({std::to_string(m.mode), components, g.pump.empty() ? "-" : g.pump,
                        fixedDecimals(g.pumpFlow_Lpm, 1), fixedDecimals(g.servedFlow_Lpm, 1),
                        fixedDecimals(g.waste_Lpm, 1)});
    }
  return t;
}

ReportTable scenarioRangesTable(const Project& project, const StudyResult& study) {
  ReportTable t;
  t.header = {"scenario", "runs", "t heat min [s]", "median", "max", "not reached", "mean COP min", "median", "max"};
  t.columnWeights = {1.8, 0.7, 1, 0.8, 0.8, 1, 1, 0.8, 0.8};
  for (std::size_t s = 0; s < project.scenarios.size(); ++s) {
    std::vector<double> heat, cop;
    int runs = 0, notReached = 0;
    for (const ArchitectureResult& r : study.architectures) {
      if (!r.verified || s >= r.scenarios.size() || !r.scenarios[s].ok) continue;
      const ScenarioResult& run = r.scenarios[s];
      ++runs;
      if (run.tHeat_s)
        heat.push_back(*run.tHeat_s);
      else
        ++notReached;
      if (run.compressorEnergy_kWh > 0) cop.push_back(run.meanCop);
    }
    std::vector<std::string> row = {project.scenarios[s].name, std::to_string(runs)};
    for (std::string& cell : range(heat, 0)) row.push_back(std::move(cell));
    row.push_back(std::to_string(notReached));
    for (std::string& cell : range(cop, 2)) row.push_back(std::move(cell));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace tmsarch
