#include <gtest/gtest.h>

#include <atomic>

#include "core/model/ProjectFile.h"
#include "core/sim/Simulator.h"
#include "tests/core/sim/HandPlant.h"

namespace tmsarch {
namespace {

class HandPlantSimulation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    project = new Project(defaultProject());
    plant = new PlantNetwork(testing::handPlant(*project));
  }
  static void TearDownTestSuite() {
    delete plant;
    delete project;
  }
  static ScenarioResult run(const std::string& name, const CancelFlag* cancel = nullptr) {
    const Scenario* s = project->findScenario(name);
    EXPECT_NE(s, nullptr) << name;
    return simulateScenario(*project, *plant, *s, defaultDriveCycle(), cancel);
  }
  static inline Project* project = nullptr;
  static inline PlantNetwork* plant = nullptr;
};

int column(const TimeSeries& s, const std::string& name) {
  for (std::size_t j = 0; j < s.columns.size(); ++j)
    if (s.columns[j].header == name) return static_cast<int>(j);
  return -1;
}

TEST_F(HandPlantSimulation, FixedTestsHoldTheirModeAndConserveEnergy) {
  for (const char* name : {"fixed-mode-1", "fixed-mode-2", "fixed-mode-6"}) {
    const auto r = run(name);
    ASSERT_TRUE(r.ok) << name << ": " << r.error;
    EXPECT_EQ(r.modesVisited.size(), 1u) << name;
    EXPECT_LT(r.energyBalanceResidual, 1e-3) << name;
    EXPECT_LT(r.auditResidual, 1e-3) << name;
    EXPECT_GT(r.energyMoved_kWh, 0.5) << name;
    EXPECT_EQ(r.series.rows.size(), 601u);
    EXPECT_GT(r.energy_kWh, 0.0);
    EXPECT_NEAR(r.energy_kWh, r.compressorEnergy_kWh + r.pumpEnergy_kWh, 1e-12);
    EXPECT_GT(r.deltaT_cabin_K, 5.0) << name;
    EXPECT_GE(r.batteryRise_K, r.deltaT_battery_K);
  }
}

TEST_F(HandPlantSimulation, WinterHeatingCopIsPlausible) {
  const auto r = run("fixed-mode-1");
  ASSERT_TRUE(r.ok) << r.error;
  // Published heating COPs of car heat pumps: > 1.7 at -20 degC, 3.26 at
  // -10 degC, 3.2 at -5 degC (resources/calibration.md); at 0 degC with a
  // warm coolant source a little higher.
  EXPECT_GT(r.meanCop, 1.7);
  EXPECT_LT(r.meanCop, 4.0);
  // Idle drivetrain carries no flow in mode 1; the radiator fan runs.
  const int q = column(r.series, "q_DT_Lpm");
  ASSERT_GE(q, 0);
  EXPECT_EQ(r.series.rows.back()[q], 0.0);
  EXPECT_NEAR(r.fanEnergy_kWh, 0.3 * 600 / 3600, 1e-9);
}

// The sequence is an output: it must start in mode 1 (everything at 0 degC)
// and stay within the plant's driving modes; comfort must be reached.
TEST_F(HandPlantSimulation, DynamicWinterTestStartsInMode1AndReachesComfort) {
  const auto r = run("dynamic-winter");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_FALSE(r.modesVisited.empty());
  EXPECT_EQ(r.modesVisited.front(), 1);
  for (int m : r.modesVisited) EXPECT_TRUE(m == 1 || m == 2 || m == 6) << m;
  ASSERT_TRUE(r.tHeat_s.has_value());
  EXPECT_GT(*r.tHeat_s, 180);
  EXPECT_LT(*r.tHeat_s, 1800);
  EXPECT_NEAR(r.tComfort_C, 18.0, 1e-12);
  EXPECT_LT(r.energyBalanceResidual, 1e-3);
  EXPECT_LT(r.auditResidual, 1e-3);
  EXPECT_EQ(r.series.rows.size(), 1801u);
}

TEST_F(HandPlantSimulation, MissingRoutingAndCancellationFailWithAReason) {
  const auto missing = run("fixed-mode-3");
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(missing.error.find("mode 3"), std::string::npos) << missing.error;
  CancelFlag cancel{true};
  const auto cancelled = run("fixed-mode-1", &cancel);
  EXPECT_FALSE(cancelled.ok);
  EXPECT_EQ(cancelled.error, "cancelled");
}

}  // namespace
}  // namespace tmsarch
