#pragma once

#include "core/model/SimulationParameters.h"

namespace tmsarch {

// Road load and powertrain of docs/method.md#vehicle at one instant.
struct VehicleLoad {
  double wheelPower_W = 0;       // F * v, negative while braking
  double batteryTraction_W = 0;  // traction or (negative) regeneration at the battery, without auxiliaries
  double drivetrainLoss_W = 0;   // heat into the drivetrain lumps
};

VehicleLoad vehicleLoad(const VehicleParameters& vehicle, double speed_mps, double acceleration_mps2);

}  // namespace tmsarch
