#include <gtest/gtest.h>

#include "core/sim/EnergyAudit.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "core/enumerate/Enumerator.h"
#include "core/model/ProjectFile.h"
#include "core/plant/PlantBuilder.h"
#include "core/sim/Simulator.h"
#include "core/valves/ValvePlacer.h"

namespace tmsarch {
namespace {

constexpr double kKelvin = 273.15;

struct Built {
  Architecture arch;
  PlantNetwork plant;
};

// Architectures of the default project from rotated mode sequences, so that
// each parameter gives another one.
Built architectureOf(const Project& project, int rotation) {
  std::vector<int> sequence(project.modes.size());
  for (std::size_t i = 0; i < sequence.size(); ++i) sequence[i] = project.modes[i].number;
  std::rotate(sequence.begin(), sequence.begin() + rotation, sequence.end());
  Built b{architectureFromSequence(project, sequence, BranchPolicy::First), {}};
  placeValves(project, b.arch);
  b.plant = buildPlant(project, b.arch);
  return b;
}

std::string elementLabel(const Project& project, const std::string& id) {
  return project.components[project.componentIndex(id)].id;
}

// The second-law and flow-sign invariants of docs/method.md#heat-pump on
// every recorded step of a run.
void expectSecondLaw(const Project& project, const ScenarioResult& r) {
  const TimeSeries& s = r.series;
  const auto power = s.values(Signal::CompressorPower);
  const auto tc = s.values(Signal::CondensingTemperature);
  const auto te = s.values(Signal::EvaporatingTemperature);
  const auto cop = s.values(Signal::HeatingCop);
  const auto lccOut = s.values(Signal::LumpTemperature, elementLabel(project, "LCC"));
  const auto chlOut = s.values(Signal::LumpTemperature, elementLabel(project, "CHL"));
  ASSERT_EQ(lccOut.size(), s.rows.size());
  ASSERT_EQ(chlOut.size(), s.rows.size());
  const auto& hp = project.parameters.heatPump;
  int running = 0;
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    if (power[i] <= 0) continue;
    ++running;
    ASSERT_GT(tc[i], lccOut[i]) << r.scenario << " t=" << i;
    ASSERT_LT(te[i], chlOut[i]) << r.scenario << " t=" << i;
    const double tcK = tc[i] + kKelvin, teK = te[i] + kKelvin;
    ASSERT_LT(cop[i], tcK / (tcK - teK)) << r.scenario << " t=" << i;  // Carnot
    // Against the coolant the heat pump serves: no heating COP above 0.7 of
    // Carnot between the LCC and chiller outlets (the best published
    // automotive units reach about half of it, resources/calibration.md).
    const double hotK = lccOut[i] + kKelvin, coldK = chlOut[i] + kKelvin;
    if (hotK > coldK) {
      ASSERT_LE(cop[i], 0.7 * hotK / (hotK - coldK)) << r.scenario << " t=" << i;
    }
    ASSERT_LE(tc[i], hp.max_condensing_C + 1e-6);
    ASSERT_GE(te[i], hp.min_evaporating_C - 1e-6);
  }
  if (r.energy_kWh > r.pumpEnergy_kWh + 1e-9) {
    EXPECT_GT(running, 0) << r.scenario;
  }
}

class EnumeratedArchitecture : public ::testing::TestWithParam<int> {};

// Every default scenario runs, its energy balances (the solver's and the
// independent audit from the recorded series) close, and the heat pump
// respects the second law at every recorded step.
TEST_P(EnumeratedArchitecture, EveryDefaultScenarioIsPhysical) {
  const Project& project = defaultProject();
  const Built b = architectureOf(project, GetParam());
  for (const Scenario& s : project.scenarios) {
    const ScenarioResult r = simulateScenario(project, b.plant, s, defaultDriveCycle());
    ASSERT_TRUE(r.ok) << s.name << ": " << r.error;
    EXPECT_LT(r.energyBalanceResidual, 1e-3) << s.name;
    EXPECT_LT(r.auditResidual, 1e-3) << s.name;
    expectSecondLaw(project, r);
    if (s.kind == Scenario::Kind::Dynamic) {
      ASSERT_TRUE(r.tHeat_s.has_value()) << s.name;
      EXPECT_EQ(r.modesVisited.front(), 1) << s.name;
    }
  }
}

// Less coolant flow never makes the heat pump heat better: halving every
// pump head starves the LCC and chiller loops. Where the LCC heats the cabin
// alone (modes 5, 6) the cabin ends colder. In mode 1 the LCC loop serves
// the cabin and the pack: less flow makes the supply hotter, and the heater
// core (limited by its air side) takes a larger share of a smaller total,
// so there the total heat to cabin and pack and the COP are what must not
// rise.
TEST_P(EnumeratedArchitecture, WeakerPumpsNeverHeatBetter) {
  const Project& project = defaultProject();
  Project weak = project;
  for (Component& c : weak.components)
    if (c.pump) c.pump->head_kPa *= 0.5;
  const Built b = architectureOf(project, GetParam());
  for (const char* name : {"fixed-mode-1", "fixed-mode-5", "fixed-mode-6"}) {
    const Scenario& s = *project.findScenario(name);
    const ScenarioResult full = simulateScenario(project, b.plant, s, defaultDriveCycle());
    const ScenarioResult half = simulateScenario(weak, b.plant, s, defaultDriveCycle());
    ASSERT_TRUE(full.ok && half.ok) << name << ": " << full.error << half.error;
    if (std::string(name) != "fixed-mode-1") {
      EXPECT_LE(half.deltaT_cabin_K, full.deltaT_cabin_K + 0.02) << name;
    }
    EXPECT_LE(half.breakdown.toCabin_kWh + half.breakdown.toBattery_kWh,
              full.breakdown.toCabin_kWh + full.breakdown.toBattery_kWh + 1e-3)
        << name;
    // The COP may rise by a hair where less flow lowers the speed, hence the
    // pressure ratio, at which the compressor's isentropic efficiency is
    // better (docs/method.md#heat-pump, the part-load case): 0.08 % in mode 5
    // of these architectures; the heat delivered above still does not rise.
    EXPECT_LE(half.meanCop, full.meanCop * 1.002) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Sequences, EnumeratedArchitecture, ::testing::Values(0, 4, 8));

// A heat flow the model declares but does not apply is caught by the
// independent audit, not by the solver's own balance alone.
TEST(EnergyAudit, SeesAHeatFlowDroppedFromTheModel) {
  const Project& project = defaultProject();
  const Built b = architectureOf(project, 0);
  const Scenario& s = *project.findScenario("fixed-mode-1");
  SimulationHooks hooks;
  hooks.dropLineLoss = true;
  const ScenarioResult r = simulateScenario(project, b.plant, s, defaultDriveCycle(), nullptr, hooks);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GT(r.auditResidual, 1e-3);
  const ScenarioResult clean = simulateScenario(project, b.plant, s, defaultDriveCycle());
  EXPECT_LT(clean.auditResidual, 1e-3);
  // The imbalance the audit finds is the heat the lines were said to lose:
  // most of it in the run that dropped it, a small part (the 1 Hz
  // trapezoids' own error) in the clean run.
  auto lineLoss_J = [](const TimeSeries& series) {
    const int time = series.find(Signal::Time);
    double loss = 0;
    for (std::size_t c = 0; c < series.columns.size(); ++c)
      if (series.columns[c].signal == Signal::BoundaryHeat && series.columns[c].subject == "line_ambient")
        for (std::size_t i = 1; i < series.rows.size(); ++i)
          loss += series.rows[i][c] * (series.rows[i][time] - series.rows[i - 1][time]);
    return std::abs(loss);
  };
  auto imbalance_J = [](const TimeSeries& series) {
    const EnergyAudit a = auditEnergy(series);
    return std::abs(a.storedChange_J - a.boundary_J);
  };
  ASSERT_GT(lineLoss_J(r.series), 0);
  EXPECT_NEAR(imbalance_J(r.series), lineLoss_J(r.series), 0.25 * lineLoss_J(r.series));
  EXPECT_LT(imbalance_J(clean.series), 0.25 * lineLoss_J(clean.series));
}

// Every architecture of the default study (150 seeded sequences) in the
// dynamic winter test: the run is physical, comfort is reached, and the
// distribution of mode sequences is printed (an output, not a target).
TEST(DefaultStudyArchitectures, DynamicWinterTestOnEveryOne) {
  Project project = defaultProject();
  EnumerationResult found = enumerateArchitectures(project, enumerationOptions(project.study));
  ASSERT_GT(found.architectures.size(), 3u);
  const Scenario& dynamic = *project.findScenario("dynamic-winter");
  std::map<std::vector<int>, int> sequences;
  for (Architecture& arch : found.architectures) {
    placeValves(project, arch);
    const PlantNetwork plant = buildPlant(project, arch);
    const ScenarioResult r = simulateScenario(project, plant, dynamic, defaultDriveCycle());
    ASSERT_TRUE(r.ok) << arch.id << ": " << r.error;
    ASSERT_TRUE(r.tHeat_s.has_value()) << arch.id;
    EXPECT_LT(r.energyBalanceResidual, 1e-3) << arch.id;
    EXPECT_LT(r.auditResidual, 1e-3) << arch.id;
    EXPECT_EQ(r.modesVisited.front(), 1) << arch.id;
    ++sequences[r.modesVisited];
  }
  for (const auto& [seq, count] : sequences) {
    std::cout << count << " x";
    for (int m : seq) std::cout << " " << m;
    std::cout << "\n";
  }
}

}  // namespace
}  // namespace tmsarch
