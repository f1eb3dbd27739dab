#include "core/report/StudyReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/model/ArchitectureFile.h"
#include "core/model/ModeAnalysis.h"
#include "core/model/ProjectSchema.h"
#include "core/report/CoverageTables.h"
#include "core/report/ExplanationReport.h"
#include "core/report/FixedDecimals.h"
#include "core/report/FrontExplanationReport.h"
#include "core/report/RobustFrontReport.h"
#include "core/report/StudyCharts.h"
#include "core/report/TuningReport.h"
#include "core/study/CoverageFigures.h"
#include "core/study/FrontExplanation.h"
#include "core/study/FrontSteps.h"
#include "core/study/Objective.h"
#include "core/study/PremiseCheck.h"
#include "core/study/ScreeningFunnel.h"
#include "core/study/TextJoin.h"

namespace tmsarch {
namespace {

std::string band(const Band& b) {
  const bool lo = std::isfinite(b.lo), hi = std::isfinite(b.hi);
  if (lo && hi) return fixedDecimals(b.lo, 0) + "-" + fixedDecimals(b.hi, 0);
  if (hi) return "< " + fixedDecimals(b.hi, 0);
  if (lo) return "> " + fixedDecimals(b.lo, 0);
  return "any";
}

std::string actionName(ThermalAction a) {
  switch (a) {
    case ThermalAction::HeatActive: return "heat (active)";
    case ThermalAction::HeatPassive: return "heat (passive)";
    case ThermalAction::CoolActive: return "cool (active)";
    case ThermalAction::CoolPassive: return "cool (passive)";
    case ThermalAction::Neutral: return "neutral";
    case ThermalAction::Off: return "off";
  }
  return "";
}

std::string seasonName(Season s) {
  switch (s) {
    case Season::Winter: return "winter";
    case Season::Summer: return "summer";
    case Season::Charging: return "charging";
  }
  return "";
}

std::string componentList(const Project& p, const std::vector<int>& components) {
  std::string out;
  for (int c : components) appendItem(out, ", ", p.components[c].id);
  return out;
}

ReportTable modesTable(const Project& p) {
  ReportTable t;
  t.header = {"mode", "season", "ambient [C]", "cabin", "battery [C]", "DT [C]", "heat transfers"};
  t.columnWeights = {0.6, 1, 1, 1.2, 1.8, 1.5, 3.6};
  for (const Mode& m : p.modes) {
    std::string edges;
    for (const HeatTransfer& e : m.edges)
      appendItem(edges, ", ", p.components[e.from].id + "->" + p.components[e.to].id);
    const ModeConditions& c = m.conditions;
    t.rows.push_back({std::to_string(m.number), seasonName(c.season), band(c.ambient_C), actionName(c.cabinAction),
                      band(c.battery_C) + " " + actionName(c.batteryAction),
                      band(c.drivetrain_C) + " " + actionName(c.drivetrainAction), edges});
  }
  return t;
}

ReportTable scenariosTable(const Project& p) {
  ReportTable t;
  t.header = {"scenario",   "kind",         "mode",    "cycle",        "duration [s]", "ambient [C]",
              "cabin0 [C]", "battery0 [C]", "DT0 [C]", "setpoint [C]", "weight"};
  t.columnWeights = {2, 1, 0.7, 1.2, 1, 1, 1, 1, 0.8, 1, 0.8};
  for (const Scenario& s : p.scenarios)
    t.rows.push_back({s.name, schema::nameOf(schema::kScenarioKinds, int(s.kind)),
                      s.kind == Scenario::Kind::Fixed ? std::to_string(s.mode) : "auto", s.cycle,
                      fixedDecimals(s.duration_s, 0), fixedDecimals(s.ambient_C, 0), fixedDecimals(s.cabin0_C, 0),
                      fixedDecimals(s.battery0_C, 0), fixedDecimals(s.drivetrain0_C, 0),
                      fixedDecimals(s.cabinSetpoint_C, 0), fixedDecimals(s.weight, 2)});
  return t;
}

ReportTable componentsTable(const Project& p) {
  ReportTable t;
  t.header = {"id", "name", "pump"};
  t.columnWeights = {1, 3, 2};
  for (const Component& c : p.components)
    t.rows.push_back({c.id, c.name,
                      c.pump ? std::string(c.pump->side == PumpSide::Inlet ? "at inlet" : "at outlet") + ", " +
                                   fixedDecimals(c.pump->head_kPa, 0) + " kPa, " +
                                   fixedDecimals(c.pump->max_flow_Lpm, 0) + " L/min"
                             : "-"});
  return t;
}

ReportTable parametersTable(const Project& p) {
  const SimulationParameters& s = p.parameters;
  ReportTable t;
  t.header = {"parameter", "value", "parameter", "value"};
  t.columnWeights = {2.2, 1, 2.2, 1};
  std::vector<std::pair<std::string, std::string>> items = {
      {"vehicle mass", fixedDecimals(s.vehicle.mass_kg, 0) + " kg"},
      {"drag coefficient", fixedDecimals(s.vehicle.drag_coefficient, 3)},
      {"frontal area", fixedDecimals(s.vehicle.frontal_area_m2, 3) + " m2"},
      {"rolling resistance", fixedDecimals(s.vehicle.rolling_resistance, 3)},
      {"drivetrain efficiency", fixedDecimals(s.vehicle.drivetrain_efficiency, 2)},
      {"regenerated share", fixedDecimals(s.vehicle.regen_share, 2)},
      {"auxiliary load", fixedDecimals(s.vehicle.aux_load_W, 0) + " W"},
      {"coolant density", fixedDecimals(s.coolant.density_kg_per_m3, 0) + " kg/m3"},
      {"coolant cp", fixedDecimals(s.coolant.cp_J_per_kgK, 0) + " J/(kg K)"},
      {"line bore", fixedDecimals(s.lines.bore_mm, 1) + " mm"},
      {"line length", fixedDecimals(s.lines.length_m, 2) + " m"},
      {"line loss", fixedDecimals(s.lines.loss_ua_W_per_K, 2) + " W/K"},
      {"heat pump max power", fixedDecimals(s.heatPump.max_power_W, 0) + " W"},
      {"compressor isentropic efficiency (peak at ratio) / motor",
       fixedDecimals(s.heatPump.isentropic_efficiency, 3) + " at " +
           fixedDecimals(s.heatPump.isentropic_efficiency_best_ratio, 1) + " / " +
           fixedDecimals(s.heatPump.motor_efficiency, 2)},
      {"compressor displacement / speed",
       fixedDecimals(s.heatPump.displacement_cm3, 0) + " cm3 / " + fixedDecimals(s.heatPump.max_speed_rpm, 0) + " rpm"},
      {"condensing max / evaporating min", fixedDecimals(s.heatPump.max_condensing_C, 0) + " / " +
                                               fixedDecimals(s.heatPump.min_evaporating_C, 0) + " degC"},
      {"T / cross / valve loss K", fixedDecimals(s.losses.t_junction, 1) + " / " +
                                       fixedDecimals(s.losses.cross_junction, 1) + " / " +
                                       fixedDecimals(s.losses.open_valve, 1)},
      {"mode hysteresis / dwell",
       fixedDecimals(s.control.hysteresis_K, 1) + " K / " + fixedDecimals(s.control.min_dwell_s, 0) + " s"},
  };
  for (std::size_t i = 0; i < items.size(); i += 2) {
    std::vector<std::string> row = {items[i].first, items[i].second, "", ""};
    if (i + 1 < items.size()) row[2] = items[i + 1].first, row[3] = items[i + 1].second;
    t.rows.push_back(row);
  }
  return t;
}

std::string studySummary(const Project& p, const StudyResult& study) {
  int verified = 0, failedScenarios = 0, runs = 0;
  for (const ArchitectureResult& r : study.architectures) {
    verified += r.verified;
    for (const ScenarioResult& s : r.scenarios) {
      ++runs;
      failedScenarios += !s.ok;
    }
  }
  std::string text = "Project \"" + p.name + "\": " + std::to_string(p.components.size()) + " components, " +
                     std::to_string(p.modes.size()) + " operating modes, " + std::to_string(p.scenarios.size()) +
                     " test scenarios. Enumeration: " + std::to_string(study.settings.sequences) + " sequences (seed " +
                     std::to_string(study.settings.seed) + ", policy " +
                     std::string(policyName(study.settings.policy)) + "), " +
                     std::to_string(study.architectures.size()) + " unique architectures, " + std::to_string(verified) +
                     " verified and simulated; " + std::to_string(runs - failedScenarios) + " of " +
                     std::to_string(runs) + " simulations succeeded.";
  if (study.settings.screen > 0) {
    // docs/method.md#screening
    const ScreeningCounts counts = screeningCounts(study);
    text += " Screening funnel: " + std::to_string(counts.screened) + " architectures ran the objective scenarios; " +
            std::to_string(counts.full) + " went on to every scenario (the " + std::to_string(study.settings.screen) +
            " best by non-dominated rank, plus the screening front); the other " +
            std::to_string(counts.screened - counts.full) + " stopped at the screen.";
  }
  if (study.cancelled) text += " The study was cancelled: the results are partial.";
  return text;
}

std::string objectiveText(const StudyResult& study) {
  std::string names;
  for (const auto& n : study.objective.scenarios) appendItem(names, ", ", n);
  const ObjectiveSpec& spec = study.objective.spec;
  std::string references;
  for (std::size_t k = 0; k < spec.terms.size() && k < study.objective.references.size(); ++k)
    appendItem(references, ", ",
               spec.terms[k].metric + (spec.terms[k].reference ? " (fixed) " : " (max) ") +
                   fixedDecimals(study.objective.references[k], 3));
  std::string text =
      "Performance objective (lower is better, docs/method.md#objective): " +
      (spec.preset.empty() ? std::string("a custom objective") : "the " + spec.preset + " preset") +
      ", j = " + signedObjectiveFormula(spec) + ", each term a weighted sum over the objective scenarios (" + names +
      ") divided by its reference; a cabin that never reaches comfort, or a target never reached, "
      "counts as the scenario duration. References: " +
      (references.empty() ? std::string("-") : references) + ". Both the complexity factor and j are minimised.";
  if (!study.objective.note.empty()) text += " Note: " + study.objective.note + ".";
  return text;
}

// How many architectures reached each target of the objective scenarios,
// and what the objective leaves out (docs/method.md#premise).
std::string premiseText(const Project& p, const StudyResult& study) {
  const PremiseCheck premise = checkPremise(p, study);
  if (premise.targets.empty()) return "Premise check: no targets in the objective scenarios.";
  std::string text = "Premise check: ";
  std::string tallies;
  for (const TargetTally& t : premise.targets) appendItem(tallies, "; ", tallyLine(t));
  text += tallies + ".";
  for (const std::string& w : premise.warnings) text += " Warning: " + w + ".";
  return text;
}

std::string frontIds(const StudyResult& study, bool paper) {
  std::string ids;
  for (const ArchitectureResult& r : study.architectures)
    if (paper ? r.paperPareto : r.pareto) appendItem(ids, " ", r.arch.id);
  return ids.empty() ? "-" : ids;
}

// The front under the project's objective beside the front under the
// paper's Eq. 9, so that a reader sees what the choice of objective changes.
ReportTable frontsTable(const StudyResult& study) {
  ReportTable t;
  const std::string own = study.objective.spec.preset.empty() ? "custom" : study.objective.spec.preset;
  t.header = {"architecture", "factor", "on the front (" + own + ")", "j (" + own + ")", "on the front (paper-eq9)",
              "j (paper-eq9)"};
  for (const ArchitectureResult& r : study.architectures) {
    if (!r.pareto && !r.paperPareto) continue;
    t.rows.push_back({r.arch.id, std::to_string(r.arch.complexity.factor), r.pareto ? "yes" : "no",
                      r.objective ? fixedDecimals(*r.objective, 3) : "-", r.paperPareto ? "yes" : "no",
                      r.paperObjective ? fixedDecimals(*r.paperObjective, 3) : "-"});
  }
  return t;
}

// What each step up the 2-D front buys: from one front member to the next
// more complex one, the objective gained per added valve or junction.
ReportTable stepsTable(const StudyResult& study) {
  ReportTable t;
  t.header = {"from", "to", "added parts", "objective j gained", "j gained per part"};
  for (const FrontStep& step : frontSteps(study.architectures)) {
    const std::optional<double> perPart = step.gainPerPart();
    t.rows.push_back({step.from, step.to, std::to_string(step.addedParts), fixedDecimals(step.gain, 4),
                      perPart ? fixedDecimals(*perPart, 4) : "-"});
  }
  return t;
}

ReportTable problemsTable(const StudyResult& study) {
  ReportTable t;
  t.header = {"architecture", "scenario", "problem"};
  t.columnWeights = {1, 1.5, 5};
  for (const ArchitectureResult& r : study.architectures) {
    if (!r.error.empty()) t.rows.push_back({r.arch.id, "-", r.error});
    for (const VerificationIssue& issue : r.verification.issues)
      t.rows.push_back({r.arch.id, issue.mode ? "mode " + std::to_string(issue.mode) : "structure", issue.reason});
    for (const ScenarioResult& s : r.scenarios)
      if (!s.ok) t.rows.push_back({r.arch.id, s.scenario, s.error});
  }
  return t;
}

ReportTable dynamicTable(const Project& p, const StudyResult& study) {
  ReportTable t;
  t.header = {"architecture", "scenario", "energy [kWh]", "t heat [s]", "modes visited", "objective j"};
  t.columnWeights = {1.2, 1.8, 1, 1, 2, 1};
  for (const ArchitectureResult& r : study.architectures) {
    if (!r.verified) continue;
    for (std::size_t s = 0; s < p.scenarios.size() && s < r.scenarios.size(); ++s) {
      if (p.scenarios[s].kind != Scenario::Kind::Dynamic) continue;
      const ScenarioResult& sr = r.scenarios[s];
      std::string visited;
      for (int m : sr.modesVisited) appendItem(visited, " -> ", std::to_string(m));
      t.rows.push_back({r.arch.id, sr.scenario, sr.ok ? fixedDecimals(sr.energy_kWh, 3) : "failed",
                        !sr.ok       ? "-"
                        : sr.tHeat_s ? fixedDecimals(*sr.tHeat_s, 0)
                                     : "not reached",
                        visited, r.objective ? fixedDecimals(*r.objective, 3) : "-"});
    }
  }
  return t;
}

ReportTable paretoTable(const StudyResult& study) {
  ReportTable t;
  t.header = {"architecture", "valves", "T", "cross", "factor", "E [kWh]", "t heat [s]", "objective j"};
  for (const ArchitectureResult& r : study.architectures) {
    if (!r.pareto) continue;
    const Complexity& c = r.arch.complexity;
    t.rows.push_back({r.arch.id, std::to_string(c.valves), std::to_string(c.tJunctions),
                      std::to_string(c.crossJunctions), std::to_string(c.factor), fixedDecimals(r.terms.energy_kWh, 3),
                      fixedDecimals(r.terms.tHeat_s, 0), fixedDecimals(*r.objective, 3)});
  }
  return t;
}

ReportTable groupsTable(const Project& p, const Architecture& arch) {
  ReportTable t;
  t.header = {"mode", "coolant groups {components} (driving pump)", "closed valves"};
  t.columnWeights = {0.6, 5, 1.6};
  for (const ModeRouting& m : arch.modes) {
    std::string groups;
    for (const GroupRouting& g : m.groups) {
      std::string group = "{";
      group += componentList(p, g.components);
      group += "}";
      if (g.pump >= 0) {
        group += " (";
        group += p.components[g.pump].id;
        group += ")";
      }
      appendItem(groups, "  ", group);
    }
    std::string closed;
    for (int line : m.closedValves) {
      std::string name = "L";
      name += std::to_string(line);
      appendItem(closed, " ", name);
    }
    t.rows.push_back({std::to_string(m.mode), groups, closed.empty() ? "-" : closed});
  }
  return t;
}

std::string linesText(const Project& p, const Architecture& arch) {
  std::string text = "Lines (L<id>: a-b, V = valve): ";
  for (std::size_t i = 0; i < arch.lines.size(); ++i) {
    const ArchLine& l = arch.lines[i];
    std::string item = "L";
    item += std::to_string(i);
    item += ": ";
    item += nodeId(p, arch, l.a);
    item += "-";
    item += nodeId(p, arch, l.b);
    if (l.valve) item += " V";
    if (i) text += ", ";
    text += item;
  }
  return text + ".";
}

// The first dynamic test the architecture ran successfully, if any.
const ScenarioResult* firstDynamicRun(const ArchitectureResult& r) {
  for (const ScenarioResult& s : r.scenarios)
    if (s.kind == Scenario::Kind::Dynamic && s.ok) return &s;
  return nullptr;
}

std::string energyFlowsCaption(const std::string& id, const ScenarioResult& run) {
  return "Where the energy of " + id + " went in " + run.scenario +
         ": electric inputs and heat sources (left), heat to the cabin, to the battery and lost to ambient (right), "
         "band widths proportional to kWh; the balance is the heat stored in the coolant, the packs and the other "
         "masses. Audit residual " +
         fixedDecimals(100 * run.auditResidual, 3) + " %.";
}

// Waste-vs-energy figures: mode 2 (the paper's Fig. 10b/11 case) first,
// then every other winter mode held by a fixed test.
std::vector<int> wasteFigureModes(const Project& p) {
  std::vector<int> modes;
  for (const Scenario& s : p.scenarios) {
    if (s.kind != Scenario::Kind::Fixed) continue;
    const int index = p.modeIndex(s.mode);
    if (index < 0 || p.modes[index].conditions.season != Season::Winter) continue;
    if (std::find(modes.begin(), modes.end(), s.mode) == modes.end()) modes.push_back(s.mode);
  }
  std::stable_partition(modes.begin(), modes.end(), [](int m) { return m == 2; });
  return modes;
}

ReportSection architectureSection(const Project& p, const ArchitectureResult& r, const StudyReportOptions& options) {
  const Architecture& arch = r.arch;
  const Complexity& c = arch.complexity;
  ReportSection section{arch.id, "Pareto architecture " + arch.id, {}};
  std::string seq;
  for (int m : arch.origin.sequence) appendItem(seq, " ", std::to_string(m));
  section.blocks.push_back(
      paragraph(std::to_string(c.valves) + " in-line valves, " + std::to_string(c.tJunctions) + " T-junctions, " +
                std::to_string(c.crossJunctions) + " cross-junctions: complexity factor " + std::to_string(c.factor) +
                (c.threeWayValves + c.fourWayValves > 0
                     ? " (" + std::to_string(c.multiwayFactor) + " with " + std::to_string(c.threeWayValves) +
                           " 3-way and " + std::to_string(c.fourWayValves) + " 4-way valves)"
                     : std::string()) +
                "; " + std::to_string(c.lines) + " lines, " + fixedDecimals(c.totalLineLength_m, 1) +
                " m. Objective j = " + (r.objective ? fixedDecimals(*r.objective, 3) : std::string("-")) +
                " (E = " + fixedDecimals(r.terms.energy_kWh, 3) +
                " kWh, t_heat = " + fixedDecimals(r.terms.tHeat_s, 0) + " s). Found by sequence " + seq + " (seed " +
                std::to_string(arch.origin.seed) + ", " + arch.origin.policy + ")."));
  std::string svg = options.drawArchitecture ? options.drawArchitecture(p, arch) : std::string();
  if (!svg.empty())
    section.blocks.push_back(figureBlock("fig-drawing-" + arch.id, svg,
                                         "Architecture " + arch.id + ": components, junctions, valves and pumps."));
  else
    section.blocks.push_back(paragraph(linesText(p, arch)));
  section.blocks.push_back(subheading("Valve schedule"));
  section.blocks.push_back(tableBlock(valveScheduleTable(p, arch)));
  section.blocks.push_back(subheading("Coolant groups per mode"));
  section.blocks.push_back(tableBlock(groupsTable(p, arch)));
  if (const ScenarioResult* run = firstDynamicRun(r)) {
    section.blocks.push_back(subheading("Dynamic test " + run->scenario + ": modes visited"));
    section.blocks.push_back(tableBlock(modeMetricsTable(*run)));
    section.blocks.push_back(subheading("Dynamic test " + run->scenario + ": flow of each group per mode"));
    section.blocks.push_back(tableBlock(groupFlowsTable(*run)));
    section.blocks.push_back(figureBlock("fig-energy-flows-" + arch.id,
                                         energyBreakdownSvg(*run, "Energy flows of " + arch.id + ", " + run->scenario),
                                         energyFlowsCaption(arch.id, *run)));
  }
  return section;
}

}  // namespace

const std::vector<std::string>& studyReportFigureIds() {
  static const std::vector<std::string> ids = {"fig-discovery",       "fig-complexity",     "fig-cabin-winter",
                                               "fig-cabin-summer",    "fig-battery-winter", "fig-battery-summer",
                                               "fig-energy-winter",   "fig-energy-summer",  "fig-dynamic-energy",
                                               "fig-dynamic-comfort", "fig-pareto"};
  return ids;
}

ReportTable valveScheduleTable(const Project& p, const Architecture& arch) {
  ReportTable t;
  t.header = {"mode"};
  std::vector<int> valves;
  for (std::size_t i = 0; i < arch.lines.size(); ++i) {
    if (!arch.lines[i].valve) continue;
    valves.push_back(static_cast<int>(i));
    std::string name = "V";
    name += std::to_string(valves.size());
    name += " L";
    name += std::to_string(i);
    name += " ";
    name += nodeId(p, arch, arch.lines[i].a);
    name += "-";
    name += nodeId(p, arch, arch.lines[i].b);
    t.header.push_back(name);
  }
  for (const ModeRouting& m : arch.modes) {
    std::vector<std::string> row = {std::to_string(m.mode)};
    for (int v : valves) {
      bool closed = std::find(m.closedValves.begin(), m.closedValves.end(), v) != m.closedValves.end();
      row.push_back(closed ? "closed" : "open");
    }
    t.rows.push_back(row);
  }
  return t;
}

ReportDocument buildStudyReport(const Project& p, const StudyResult& study, const StudyReportOptions& options) {
  ReportDocument doc;
  doc.title = "tmsarch study report: " + p.name;
  doc.subtitle = options.generatedAt;

  ReportSection setup{"setup", "Study setup", {}};
  setup.blocks.push_back(paragraph(studySummary(p, study)));
  setup.blocks.push_back(subheading("Operating modes"));
  setup.blocks.push_back(tableBlock(modesTable(p)));
  setup.blocks.push_back(subheading("Test scenarios"));
  setup.blocks.push_back(tableBlock(scenariosTable(p)));
  setup.blocks.push_back(subheading("Components"));
  setup.blocks.push_back(tableBlock(componentsTable(p)));
  setup.blocks.push_back(subheading("Parameters"));
  setup.blocks.push_back(tableBlock(parametersTable(p)));
  setup.blocks.push_back(paragraph(objectiveText(study)));
  doc.sections.push_back(std::move(setup));

  ReportSection complexity{"complexity", "Enumeration and complexity", {}};
  complexity.blocks.push_back(figureBlock(
      "fig-discovery", discoveryChartSvg(study),
      std::string("Unique architectures found against ") + (study.settings.exhaustive ? "states" : "sequences") +
          " explored" + (study.enumeration.completed ? "." : " (the search stopped at its budget).")));
  complexity.blocks.push_back(paragraph(coverageSentence(studyCoverage(study))));
  complexity.blocks.push_back(tableBlock(complexityDistributionTable(studyComplexityDistribution(study))));
  complexity.blocks.push_back(figureBlock("fig-complexity", complexityChartSvg(study),
                                          "In-line valves, T-junctions and cross-junctions of every architecture "
                                          "(paper Fig. 6); their sum is the complexity factor."));
  ReportTable problems = problemsTable(study);
  if (!problems.rows.empty()) {
    complexity.blocks.push_back(subheading("Problems"));
    complexity.blocks.push_back(tableBlock(problems));
  }
  doc.sections.push_back(std::move(complexity));

  ReportSection fixed{"fixed", "Fixed-mode tests", {}};
  fixed.blocks.push_back(paragraph(
      "Each mode held for its scenario's duration from the initial temperatures of paper Table 2; one marker per "
      "architecture and mode. Missing markers are failed simulations (see Problems)."));
  const std::pair<Season, std::string> seasons[] = {{Season::Winter, "winter"}, {Season::Summer, "summer"}};
  const std::pair<FixedMetric, std::string> metrics[] = {
      {FixedMetric::CabinChange, "cabin"}, {FixedMetric::BatteryRise, "battery"}, {FixedMetric::Energy, "energy"}};
  for (const auto& [metric, key] : metrics)
    for (const auto& [season, name] : seasons)
      fixed.blocks.push_back(figureBlock("fig-" + key + "-" + name, fixedTestChartSvg(p, study, season, metric),
                                         key == "cabin"     ? "Cabin temperature change, " + name + " modes (Fig. 7)."
                                         : key == "battery" ? "Battery temperature rise, " + name + " modes (Fig. 9)."
                                                            : "Energy per mode, " + name + " modes (Fig. 10)."));
  doc.sections.push_back(std::move(fixed));

  ReportSection dynamic{"dynamic", "Dynamic test", {}};
  dynamic.blocks.push_back(figureBlock("fig-dynamic-energy", dynamicEnergyChartSvg(p, study),
                                       "Total energy of compressor and pumps in the dynamic test (Fig. 13)."));
  dynamic.blocks.push_back(figureBlock("fig-dynamic-comfort", dynamicComfortChartSvg(p, study),
                                       "Time until the cabin passes T_comfort = T0 + 0.9 (T_set - T0) (Fig. 13); "
                                       "grey bars: not reached within the test."));
  dynamic.blocks.push_back(tableBlock(dynamicTable(p, study)));
  ReportTable sequences = modeSequencesTable(study);
  if (!sequences.rows.empty()) {
    dynamic.blocks.push_back(subheading("Mode sequences in the dynamic test"));
    dynamic.blocks.push_back(paragraph(
        "The supervisor chooses the modes from the temperatures (docs/method.md#mode-selection); the sequence is an "
        "outcome of each architecture's flows and heat pump, counted here over the verified architectures whose run "
        "succeeded."));
    dynamic.blocks.push_back(tableBlock(sequences));
  }
  dynamic.blocks.push_back(subheading("Warm-up time and heat pump COP over the architectures"));
  dynamic.blocks.push_back(tableBlock(scenarioRangesTable(p, study)));
  for (const ArchitectureResult& r : study.architectures) {
    const ScenarioResult* run = r.pareto ? firstDynamicRun(r) : nullptr;
    if (!run) continue;
    dynamic.blocks.push_back(figureBlock(
        "fig-energy-flows", energyBreakdownSvg(*run, "Energy flows of " + r.arch.id + ", " + run->scenario),
        energyFlowsCaption(r.arch.id, *run) + " First Pareto architecture; every Pareto page has its own."));
    break;
  }
  doc.sections.push_back(std::move(dynamic));

  ReportSection waste{"waste", "Coolant waste and energy", {}};
  waste.blocks.push_back(paragraph(
      "Coolant waste is the flow a group's driving pump moves beyond the flow that passes every component the group "
      "serves: coolant diverted into branches that serve nothing (paper Fig. 11c). One point per architecture; "
      "Pareto architectures in green, labelled."));
  for (int mode : wasteFigureModes(p)) {
    std::string svg = wasteEnergyChartSvg(p, study, mode);
    if (svg.empty()) continue;
    waste.blocks.push_back(figureBlock("fig-waste-mode-" + std::to_string(mode), svg,
                                       "Coolant waste in mode " + std::to_string(mode) +
                                           " against the energy of its fixed test (paper Figs. 10b, 11)."));
  }
  if (waste.blocks.size() > 1) doc.sections.push_back(std::move(waste));

  ReportSection pareto{"pareto", "Pareto front", {}};
  pareto.blocks.push_back(
      figureBlock("fig-pareto", paretoChartSvg(study),
                  "Complexity factor against performance objective (Fig. 14); the front (green) is exact."));
  pareto.blocks.push_back(paragraph(objectiveText(study)));
  pareto.blocks.push_back(paragraph(premiseText(p, study)));
  pareto.blocks.push_back(tableBlock(paretoTable(study)));
  pareto.blocks.push_back(subheading("Front under the project's objective and under the paper's Eq. 9"));
  pareto.blocks.push_back(paragraph("Front under the project's objective: " + frontIds(study, false) +
                                    ". Front under Eq. 9: " + frontIds(study, true) + "."));
  pareto.blocks.push_back(tableBlock(frontsTable(study)));
  pareto.blocks.push_back(subheading("What each step up the front buys"));
  pareto.blocks.push_back(tableBlock(stepsTable(study)));
  doc.sections.push_back(std::move(pareto));
  if (study.tuning.ran) doc.sections.push_back(tuningSection(study));
  if (study.uncertainty.samples > 0) doc.sections.push_back(robustFrontSection(study));
  doc.sections.push_back(frontExplanationSection(explainFront(p, study)));

  for (const ArchitectureResult& r : study.architectures)
    if (r.pareto) doc.sections.push_back(architectureSection(p, r, options));
  return doc;
}

}  // namespace tmsarch
