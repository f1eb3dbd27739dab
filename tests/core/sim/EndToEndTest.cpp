#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "enumerate/Enumerator.h"
#include "model/ProjectFile.h"
#include "plant/PlantBuilder.h"
#include "sim/Simulator.h"
#include "valves/ValvePlacer.h"

namespace tmsarch {
namespace {

// The full pipeline on enumerated architectures: every default scenario
// runs, conserves energy, and the dynamic winter test behaves as SPEC 7.6
// describes.
class EnumeratedArchitecture : public ::testing::TestWithParam<int> {};

TEST_P(EnumeratedArchitecture, EveryDefaultScenarioRunsAndConservesEnergy) {
  const Project& project = defaultProject();
  std::vector<int> sequence(project.modes.size());
  for (std::size_t i = 0; i < sequence.size(); ++i) sequence[i] = project.modes[i].number;
  // Rotate the sequence so that each parameter gives another architecture.
  std::rotate(sequence.begin(), sequence.begin() + GetParam(), sequence.end());
  Architecture arch = architectureFromSequence(project, sequence, BranchPolicy::First);
  placeValves(project, arch);
  const PlantNetwork plant = buildPlant(project, arch);
  for (const Scenario& s : project.scenarios) {
    const ScenarioResult r = simulateScenario(project, arch, plant, s, defaultDriveCycle());
    ASSERT_TRUE(r.ok) << s.name << ": " << r.error;
    EXPECT_LT(r.energyBalanceResidual, 1e-3) << s.name;
    if (s.kind == Scenario::Kind::Dynamic) {
      EXPECT_EQ(r.modesVisited, (std::vector<int>{1, 2, 6})) << s.name;
      ASSERT_TRUE(r.tHeat_s.has_value());
      EXPECT_GT(*r.tHeat_s, 180);
      EXPECT_LT(*r.tHeat_s, 900);
    }
    if (s.name == "fixed-mode-1") {
      EXPECT_GT(r.meanCop, 1.5);
      EXPECT_LT(r.meanCop, 3.5);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sequences, EnumeratedArchitecture, ::testing::Values(0, 4, 8));

}  // namespace
}  // namespace tmsarch

namespace tmsarch {
namespace {

// The results below depend on the calibrated battery thermal mass
// (resources/calibration.md); the shipped default project must carry it.
TEST(DefaultStudyArchitectures, DefaultProjectCarriesTheCalibratedBatteryMass) {
  const Project& p = defaultProject();
  EXPECT_EQ(p.components[p.componentIndex("BAT")].param("thermal_mass_J_per_K"), 0.7e6);
}

// Every architecture of the default study (150 seeded sequences): the
// dynamic winter test visits 1 -> 2 -> 6 and reaches comfort in 3-15
// minutes, the fixed mode-1 heating COP is plausible.
TEST(DefaultStudyArchitectures, DynamicWinterTestOnEveryOne) {
  Project project = defaultProject();
  EnumerationResult found = enumerateArchitectures(project, enumerationOptions(project.study));
  ASSERT_GT(found.architectures.size(), 3u);
  const Scenario& dynamic = *project.findScenario("dynamic-winter");
  const Scenario& mode1 = *project.findScenario("fixed-mode-1");
  for (Architecture& arch : found.architectures) {
    placeValves(project, arch);
    const PlantNetwork plant = buildPlant(project, arch);
    const ScenarioResult r = simulateScenario(project, arch, plant, dynamic, defaultDriveCycle());
    ASSERT_TRUE(r.ok) << arch.id << ": " << r.error;
    EXPECT_EQ(r.modesVisited, (std::vector<int>{1, 2, 6})) << arch.id;
    ASSERT_TRUE(r.tHeat_s.has_value()) << arch.id;
    EXPECT_GT(*r.tHeat_s, 180) << arch.id;
    EXPECT_LT(*r.tHeat_s, 900) << arch.id;
    EXPECT_LT(r.energyBalanceResidual, 1e-3) << arch.id;
    const ScenarioResult f = simulateScenario(project, arch, plant, mode1, defaultDriveCycle());
    ASSERT_TRUE(f.ok) << arch.id << ": " << f.error;
    EXPECT_GT(f.meanCop, 1.5) << arch.id;
    EXPECT_LT(f.meanCop, 3.5) << arch.id;
  }
  std::cout << found.architectures.size() << " architectures simulated\n";
}

}  // namespace
}  // namespace tmsarch
