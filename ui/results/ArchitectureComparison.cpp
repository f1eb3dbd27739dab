#include "ui/results/ArchitectureComparison.h"

#include <QCoreApplication>
#include <QStringList>
#include <cmath>

#include "core/study/ScenarioExplanation.h"
#include "core/study/StudyMetrics.h"

namespace tmsarch::ui {
namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("ArchitectureComparison", text);
}

QString number(double v, int decimals) {
  return QString::number(v, 'f', decimals);
}

std::optional<double> finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

// Builds rows and decides which architecture each favours.
class RowMaker {
 public:
  RowMaker(const ArchitectureResult& first, const ArchitectureResult& second)
      : firstId_(QString::fromStdString(first.arch.id)), secondId_(QString::fromStdString(second.arch.id)) {}

  ComparisonRow make(const QString& scenario, const QString& quantity, std::optional<double> a, std::optional<double> b,
                     int decimals, BetterWhen when) const {
    ComparisonRow row;
    row.scenario = scenario;
    row.quantity = quantity;
    row.first = a;
    row.second = b;
    row.firstText = a ? number(*a, decimals) : QStringLiteral("-");
    row.secondText = b ? number(*b, decimals) : QStringLiteral("-");
    row.betterWhen = when;
    judge(row);
    return row;
  }

  // Decided on the texts shown, so that two values the table shows alike
  // are never called different.
  void judge(ComparisonRow& row) const {
    row.favours = Favours::Neither;
    row.verdict.clear();
    if (!row.first || !row.second) return;
    if (row.firstText == row.secondText) {
      row.favours = Favours::Same;
      row.verdict = tr("same");
      return;
    }
    if (row.betterWhen == BetterWhen::None) return;
    const bool firstLower = *row.first < *row.second;
    const bool firstWins = row.betterWhen == BetterWhen::Lower ? firstLower : !firstLower;
    row.favours = firstWins ? Favours::First : Favours::Second;
    row.verdict =
        tr("%1 (%2 is better)")
            .arg(firstWins ? firstId_ : secondId_, row.betterWhen == BetterWhen::Lower ? tr("lower") : tr("higher"));
  }

  const QString& id(bool first) const { return first ? firstId_ : secondId_; }

 private:
  QString firstId_, secondId_;
};

// "label a vs b unit" when the two differ as shown, else nothing.
void addDifference(QStringList& parts, const QString& label, double a, double b, int decimals, const QString& unit) {
  if (!std::isfinite(a) || !std::isfinite(b)) return;
  const QString ta = number(a, decimals), tb = number(b, decimals);
  if (ta == tb) return;
  parts << QStringLiteral("%1 %2 vs %3%4").arg(label, ta, tb, unit.isEmpty() ? QString() : QStringLiteral(" ") + unit);
}

double copIfRan(const ScenarioResult& r) {
  return r.compressorEnergy_kWh > 0 ? r.meanCop : NAN;
}

// Where the energy difference comes from, in the model's own terms
// (docs/method.md#metrics): the electric consumers, the compressor's COP,
// the coolant pumped past every served component, the heat delivered.
QString energyReason(const RowMaker& maker, const ComparisonRow& row, const ScenarioResult& a,
                     const ScenarioResult& b) {
  if (row.favours != Favours::First && row.favours != Favours::Second) return {};
  QStringList parts;
  addDifference(parts, tr("compressor"), a.compressorEnergy_kWh, b.compressorEnergy_kWh, 3, tr("kWh"));
  addDifference(parts, tr("mean COP"), copIfRan(a), copIfRan(b), 2, QString());
  addDifference(parts, tr("pumps"), a.pumpEnergy_kWh, b.pumpEnergy_kWh, 3, tr("kWh"));
  addDifference(parts, tr("coolant waste"), fixedModeWaste_Lpm(a), fixedModeWaste_Lpm(b), 1, tr("L/min"));
  addDifference(parts, tr("heaters"), a.heaterEnergy_kWh, b.heaterEnergy_kWh, 3, tr("kWh"));
  addDifference(parts, tr("heat to cabin"), a.breakdown.toCabin_kWh, b.breakdown.toCabin_kWh, 3, tr("kWh"));
  if (parts.isEmpty()) return {};
  const bool firstUsesMore = a.energy_kWh > b.energy_kWh;
  return tr("%1 uses %2 kWh more: %3")
      .arg(maker.id(firstUsesMore), number(std::abs(a.energy_kWh - b.energy_kWh), 3), parts.join(QStringLiteral("; ")));
}

QString heatTimeReason(const ComparisonRow& row, const ScenarioResult& a, const ScenarioResult& b) {
  if (row.favours != Favours::First && row.favours != Favours::Second) return {};
  QStringList parts;
  addDifference(parts, tr("heat to cabin"), a.breakdown.toCabin_kWh, b.breakdown.toCabin_kWh, 3, tr("kWh"));
  addDifference(parts, tr("mean COP"), copIfRan(a), copIfRan(b), 2, QString());
  addDifference(parts, tr("heaters"), a.heaterEnergy_kWh, b.heaterEnergy_kWh, 3, tr("kWh"));
  return parts.join(QStringLiteral("; "));
}

QString copReason(const ComparisonRow& row, const ScenarioResult& a, const ScenarioResult& b) {
  if (row.favours != Favours::First && row.favours != Favours::Second) return {};
  QStringList parts;
  addDifference(parts, tr("condensing"), meanCondensing_C(a), meanCondensing_C(b), 1, tr("°C"));
  addDifference(parts, tr("evaporating"), meanEvaporating_C(a), meanEvaporating_C(b), 1, tr("°C"));
  return parts.join(QStringLiteral("; "));
}

QString pumpReason(const ComparisonRow& row, const ScenarioResult& a, const ScenarioResult& b) {
  if (row.favours != Favours::First && row.favours != Favours::Second) return {};
  QStringList parts;
  addDifference(parts, tr("coolant waste"), fixedModeWaste_Lpm(a), fixedModeWaste_Lpm(b), 1, tr("L/min"));
  return parts.join(QStringLiteral("; "));
}

void addArchitectureRows(std::vector<ComparisonRow>& rows, const RowMaker& maker, const Project& project,
                         const ArchitectureResult& a, const ArchitectureResult& b) {
  const QString where = tr("architecture");
  struct Figure {
    StudyMetric metric;
    QString quantity;
    int decimals;
  };
  const Figure figures[] = {
      {StudyMetric::Objective, tr("performance objective"), 4},
      {StudyMetric::ComplexityFactor, tr("complexity factor"), 0},
      {StudyMetric::MultiwayFactor, tr("complexity, multi-way valves once"), 0},
      {StudyMetric::Valves, tr("valves"), 0},
  };
  for (const Figure& f : figures)
    rows.push_back(maker.make(where, f.quantity, metricValue(project, a, f.metric), metricValue(project, b, f.metric),
                              f.decimals, BetterWhen::Lower));
}

void addScenarioRows(std::vector<ComparisonRow>& rows, const RowMaker& maker, const Scenario& scenario,
                     const ScenarioResult& a, const ScenarioResult& b) {
  const QString where = QString::fromStdString(scenario.name);
  if (!a.ok || !b.ok) {
    ComparisonRow row = maker.make(where, tr("run"), std::nullopt, std::nullopt, 0, BetterWhen::None);
    row.firstText = a.ok ? tr("ok") : tr("failed");
    row.secondText = b.ok ? tr("ok") : tr("failed");
    row.reason = QString::fromStdString(a.ok ? b.error : a.error);
    rows.push_back(row);
    return;
  }
  ComparisonRow energy = maker.make(where, tr("energy [kWh]"), a.energy_kWh, b.energy_kWh, 3, BetterWhen::Lower);
  energy.reason = energyReason(maker, energy, a, b);
  rows.push_back(energy);

  // Comfort not reached counts as the whole run, as in the objective.
  auto heatTime = [&](const ScenarioResult& r) { return r.tHeat_s ? *r.tHeat_s : scenario.duration_s; };
  ComparisonRow heat = maker.make(where, tr("time to comfort [s]"), heatTime(a), heatTime(b), 0, BetterWhen::Lower);
  if (!a.tHeat_s) heat.firstText = tr("not reached");
  if (!b.tHeat_s) heat.secondText = tr("not reached");
  maker.judge(heat);
  heat.reason = heatTimeReason(heat, a, b);
  rows.push_back(heat);

  ComparisonRow cop =
      maker.make(where, tr("mean COP"), finite(copIfRan(a)), finite(copIfRan(b)), 2, BetterWhen::Higher);
  cop.reason = copReason(cop, a, b);
  rows.push_back(cop);

  if (scenario.kind == Scenario::Kind::Fixed)
    rows.push_back(maker.make(where, tr("coolant waste [L/min]"), finite(fixedModeWaste_Lpm(a)),
                              finite(fixedModeWaste_Lpm(b)), 1, BetterWhen::Lower));
  rows.push_back(maker.make(where, tr("compressor energy [kWh]"), a.compressorEnergy_kWh, b.compressorEnergy_kWh, 3,
                            BetterWhen::Lower));
  ComparisonRow pumps =
      maker.make(where, tr("pump energy [kWh]"), a.pumpEnergy_kWh, b.pumpEnergy_kWh, 3, BetterWhen::Lower);
  pumps.reason = pumpReason(pumps, a, b);
  rows.push_back(pumps);
  rows.push_back(maker.make(where, tr("battery rise [K]"), a.batteryRise_K, b.batteryRise_K, 2, BetterWhen::Lower));
  rows.push_back(maker.make(where, tr("heat to cabin [kWh]"), a.breakdown.toCabin_kWh, b.breakdown.toCabin_kWh, 3,
                            BetterWhen::None));
  rows.push_back(maker.make(where, tr("heat to battery [kWh]"), a.breakdown.toBattery_kWh, b.breakdown.toBattery_kWh, 3,
                            BetterWhen::None));
}

}  // namespace

std::vector<ComparisonRow> compareArchitectures(const Project& project, const ArchitectureResult& first,
                                                const ArchitectureResult& second) {
  std::vector<ComparisonRow> rows;
  const RowMaker maker(first, second);
  addArchitectureRows(rows, maker, project, first, second);
  for (std::size_t s = 0; s < project.scenarios.size(); ++s) {
    if (s >= first.scenarios.size() || s >= second.scenarios.size()) break;
    addScenarioRows(rows, maker, project.scenarios[s], first.scenarios[s], second.scenarios[s]);
  }
  return rows;
}

}  // namespace tmsarch::ui
