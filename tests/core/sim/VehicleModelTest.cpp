#include <gtest/gtest.h>

#include "core/sim/VehicleModel.h"

namespace tmsarch {
namespace {

TEST(VehicleModel, CruiseRoadLoadByHand) {
  // 20 m/s: drag 0.5*1.2*0.426*3.435*400 = 351.1944 N, rolling 0.009*3084*9.81 = 272.28636 N.
  const auto load = vehicleLoad(VehicleParameters{}, 20.0, 0.0);
  EXPECT_NEAR(load.wheelPower_W, 20.0 * (351.1944 + 272.28636), 1e-2);
  EXPECT_NEAR(load.batteryTraction_W, load.wheelPower_W / 0.9, 1e-9);
  EXPECT_NEAR(load.drivetrainLoss_W, load.wheelPower_W * (1 / 0.9 - 1), 1e-9);
}

TEST(VehicleModel, BrakingRecoversItsShareThroughTheDrivetrain) {
  // 10 m/s, -2 m/s^2: F = -6168 + 87.7986 + 272.28636 = -5807.915 N.
  const auto load = vehicleLoad(VehicleParameters{}, 10.0, -2.0);
  const double wheel = 10.0 * (-6168.0 + 87.7986 + 272.28636);
  EXPECT_NEAR(load.wheelPower_W, wheel, 1e-2);
  EXPECT_NEAR(load.batteryTraction_W, 0.7 * wheel * 0.9, 1e-2);
  EXPECT_NEAR(load.drivetrainLoss_W, -0.7 * wheel * 0.1, 1e-2);
}

TEST(VehicleModel, StandingStillDoesNoWork) {
  const auto load = vehicleLoad(VehicleParameters{}, 0.0, 0.0);
  EXPECT_EQ(load.wheelPower_W, 0.0);
  EXPECT_EQ(load.drivetrainLoss_W, 0.0);
}

}  // namespace
}  // namespace tmsarch
