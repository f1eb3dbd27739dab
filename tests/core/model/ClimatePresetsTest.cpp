// The climate presets of docs/method.md#test-cases on the default project's
// 13 modes: every generated scenario written out by hand from the rules.

#include <gtest/gtest.h>

#include "core/model/ClimatePresets.h"
#include "core/model/ProjectFile.h"

namespace tmsarch {
namespace {

Scenario scenario(const std::string& name, Scenario::Kind kind, int mode, double duration, double ambient,
                  double battery, double drivetrain, double setpoint, double solar) {
  Scenario s;
  s.name = name;
  s.kind = kind;
  s.mode = mode;
  s.cycle = "US06";
  s.duration_s = duration;
  s.ambient_C = ambient;
  s.cabin0_C = ambient;
  s.battery0_C = battery;
  s.drivetrain0_C = drivetrain;
  s.cabinSetpoint_C = setpoint;
  s.solar_W = solar;
  s.weight = 1.0;
  return s;
}

constexpr auto F = Scenario::Kind::Fixed;
constexpr auto D = Scenario::Kind::Dynamic;

void expectSuite(const std::vector<Scenario>& got, const std::vector<Scenario>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].name, want[i].name);
    EXPECT_EQ(got[i].battery0_C, want[i].battery0_C) << want[i].name;
    EXPECT_EQ(got[i].drivetrain0_C, want[i].drivetrain0_C) << want[i].name;
    EXPECT_TRUE(got[i] == want[i]) << want[i].name;
  }
}

// Winter modes 1-6 and charging mode 7 have "ambient max 20"; the battery
// and drivetrain start at -10 where their band holds it, 1 K inside the
// band otherwise (bands 25..40 -> 26, 15..25 -> 16, min 25 -> 26).
TEST(ClimatePresets, MinusTenGivesTheWinterModesTheChargingModeAndADynamicTest) {
  expectSuite(climateSuite(defaultProject(), -10),
              {
                  scenario("minus10C-fixed-mode-1", F, 1, 600, -10, -10, -10, 20, 0),
                  scenario("minus10C-fixed-mode-2", F, 2, 600, -10, -10, 26, 20, 0),
                  scenario("minus10C-fixed-mode-3", F, 3, 600, -10, 26, 26, 20, 0),
                  scenario("minus10C-fixed-mode-4", F, 4, 600, -10, 26, -10, 20, 0),
                  scenario("minus10C-fixed-mode-5", F, 5, 600, -10, 16, -10, 20, 0),
                  scenario("minus10C-fixed-mode-6", F, 6, 600, -10, 16, 26, 20, 0),
                  scenario("minus10C-charging-mode-7", F, 7, 1800, -10, -10, -10, 20, 0),
                  scenario("minus10C-dynamic", D, 0, 1800, -10, -10, -10, 20, 0),
              });
}

// Summer modes 8-13 ("ambient min 20"); 45 lies above the battery's 25..40
// band (-> 39) and the drivetrain's "max 35" (-> 34), inside "min 35" and
// "min 40" (-> 45). No charging mode applies above 20 degC.
TEST(ClimatePresets, FortyFiveGivesTheSummerModesAndADynamicTest) {
  expectSuite(climateSuite(defaultProject(), 45),
              {
                  scenario("plus45C-fixed-mode-8", F, 8, 600, 45, 39, 45, 22, 600),
                  scenario("plus45C-fixed-mode-9", F, 9, 600, 45, 45, 45, 22, 600),
                  scenario("plus45C-fixed-mode-10", F, 10, 600, 45, 39, 34, 22, 600),
                  scenario("plus45C-fixed-mode-11", F, 11, 600, 45, 45, 34, 22, 600),
                  scenario("plus45C-fixed-mode-12", F, 12, 600, 45, 24, 34, 22, 600),
                  scenario("plus45C-fixed-mode-13", F, 13, 600, 45, 24, 45, 22, 600),
                  scenario("plus45C-dynamic", D, 0, 1800, 45, 45, 45, 22, 600),
              });
}

// At 35 degC the soak temperature lies on the drivetrain bands' shared edge
// (max 35 | min 35): the start moves 1 K inside each.
TEST(ClimatePresets, ThirtyFiveStartsOffTheSharedBandEdge) {
  const auto suite = climateSuite(defaultProject(), 35);
  ASSERT_EQ(suite.size(), 7u);
  EXPECT_EQ(suite[0].name, "plus35C-fixed-mode-8");
  EXPECT_EQ(suite[0].battery0_C, 35);
  EXPECT_EQ(suite[0].drivetrain0_C, 36);
  EXPECT_EQ(suite[2].name, "plus35C-fixed-mode-10");
  EXPECT_EQ(suite[2].drivetrain0_C, 34);
  EXPECT_EQ(suite[4].battery0_C, 24);
}

// The rule reproduces the paper's Table 2 at 0 degC: the default project's
// winter fixed tests are the 0 degC preset's, name and cycle aside.
TEST(ClimatePresets, ZeroReproducesTheDefaultProjectsWinterFixedTests) {
  const auto suite = climateSuite(defaultProject(), 0, "default");
  int compared = 0;
  for (const Scenario& s : suite) {
    if (s.kind != Scenario::Kind::Fixed || s.mode == 7) continue;
    Scenario same = s;
    same.name = "fixed-mode-" + std::to_string(s.mode);
    const auto& all = defaultProject().scenarios;
    const auto it = std::find_if(all.begin(), all.end(), [&](const Scenario& d) { return d.name == same.name; });
    ASSERT_NE(it, all.end()) << same.name;
    EXPECT_TRUE(*it == same) << same.name;
    ++compared;
  }
  EXPECT_EQ(compared, 6);
  EXPECT_EQ(suite.front().name, "0C-fixed-mode-1");
}

TEST(ClimatePresets, MinusTwentyHasTheSameTestsAsMinusTen) {
  const auto suite = climateSuite(defaultProject(), -20, "WLTC3b");
  ASSERT_EQ(suite.size(), 8u);
  EXPECT_EQ(suite[6].name, "minus20C-charging-mode-7");
  EXPECT_EQ(suite[6].battery0_C, -20);
  EXPECT_EQ(suite[7].cycle, "WLTC3b");
  EXPECT_TRUE(validateProject(withScenarios(defaultProject(), suite)).empty());
}

TEST(ClimatePresets, ATemperatureThatIsNoPresetIsRejectedWithTheList) {
  try {
    climateSuite(defaultProject(), 5);
    FAIL() << "5 degC is no preset";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).message, "no climate preset for this temperature");
    EXPECT_EQ(e.diagnostics().at(0).fix, "use one of -20, -10, 0, 35, 45 (degC)");
  }
}

TEST(ClimatePresets, MergingReplacesScenariosOfTheSameNameInPlace) {
  Project p;
  Scenario a, b;
  a.name = "keep";
  b.name = "minus10C-dynamic";
  b.duration_s = 5;
  p.scenarios = {a, b};
  const auto suite = climateSuite(defaultProject(), -10);
  const Project merged = withScenarios(p, suite);
  ASSERT_EQ(merged.scenarios.size(), 1 + suite.size());
  EXPECT_EQ(merged.scenarios[0].name, "keep");
  EXPECT_TRUE(merged.scenarios[1] == suite.back()) << "replaced where it was";
  EXPECT_EQ(merged.scenarios[2].name, "minus10C-fixed-mode-1");
}

TEST(ClimatePresets, Labels) {
  EXPECT_EQ(climateLabel(-20), "minus20C");
  EXPECT_EQ(climateLabel(0), "0C");
  EXPECT_EQ(climateLabel(35), "plus35C");
}

}  // namespace
}  // namespace tmsarch
