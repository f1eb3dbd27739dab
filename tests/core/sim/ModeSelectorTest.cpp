#include <gtest/gtest.h>

#include <cmath>

#include "core/model/ProjectFile.h"
#include "core/sim/ModeSelector.h"

namespace tmsarch {
namespace {

class Supervisor : public ::testing::Test {
 protected:
  void SetUp() override {
    const Project p = defaultProject();
    std::vector<ModeSelector::Candidate> c;
    for (int number : {1, 2, 6, 7}) c.push_back({number, p.modes[p.modeIndex(number)].conditions});
    selector = std::make_unique<ModeSelector>(c, 2.0, 10.0);
  }
  SupervisorInputs at(double battery, double dt) {
    SupervisorInputs in;
    in.ambient_C = 0;
    in.cabinSetpoint_C = 20;
    in.battery_C = battery;
    in.drivetrainMax_C = dt;
    return in;
  }
  std::unique_ptr<ModeSelector> selector;
};

TEST_F(Supervisor, StartsInTheFirstMatchingDrivingMode) {
  EXPECT_EQ(selector->initial(at(0, 0)), 1);
  EXPECT_EQ(selector->initial(at(0, 30)), 2);
  EXPECT_EQ(selector->initial(at(16, 30)), 6);
}

TEST_F(Supervisor, HysteresisKeepsTheModeUntilTwoKelvinPastItsBand) {
  EXPECT_EQ(selector->next(1, 100, at(0, 26.9)), 1);
  EXPECT_EQ(selector->next(1, 100, at(0, 27.1)), 2);
  EXPECT_EQ(selector->next(2, 100, at(0, 23.1)), 2);
  EXPECT_EQ(selector->next(2, 100, at(0, 22.9)), 1);
  EXPECT_EQ(selector->next(2, 100, at(16.9, 30)), 2);
  EXPECT_EQ(selector->next(2, 100, at(17.1, 30)), 6);
}

TEST_F(Supervisor, AQuantityCrossesAThresholdOnlyPastTheHysteresis) {
  // Leaving mode 1 because the drivetrain passed 25 + 2: the battery at 16
  // has not passed 15 + 2, so it still counts as "below 15" -> mode 2, not 6.
  EXPECT_EQ(selector->next(1, 100, at(16, 27.5)), 2);
  // Once it has, mode 6.
  EXPECT_EQ(selector->next(1, 100, at(17.5, 27.5)), 6);
  // Leaving mode 2 because the battery passed 17: the drivetrain at 24 is
  // still "above 25" -> mode 6.
  EXPECT_EQ(selector->next(2, 100, at(17.5, 24)), 6);
}

TEST_F(Supervisor, MinimumDwellDelaysASwitch) {
  EXPECT_EQ(selector->next(1, 9.0, at(0, 40)), 1);
  EXPECT_EQ(selector->next(1, 10.0, at(0, 40)), 2);
}

TEST_F(Supervisor, ChargingModeNeverChosenWhileDriving) {
  const Project p = defaultProject();
  const auto& charging = p.modes[p.modeIndex(7)].conditions;
  EXPECT_TRUE(std::isinf(ModeSelector::violation(charging, at(0, 0), 0)));
}

}  // namespace
}  // namespace tmsarch
