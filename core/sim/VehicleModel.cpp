#include "core/sim/VehicleModel.h"

namespace tmsarch {

VehicleLoad vehicleLoad(const VehicleParameters& p, double v, double a) {
  constexpr double g = 9.81;
  VehicleLoad load;
  if (v <= 0) return load;  // standing: no wheel power, rolling resistance does no work
  const double force = p.mass_kg * a + 0.5 * p.air_density_kg_per_m3 * p.drag_coefficient * p.frontal_area_m2 * v * v +
                       p.rolling_resistance * p.mass_kg * g;
  load.wheelPower_W = force * v;
  const double eta = p.drivetrain_efficiency;
  if (load.wheelPower_W >= 0) {
    load.batteryTraction_W = load.wheelPower_W / eta;
    load.drivetrainLoss_W = load.wheelPower_W * (1.0 / eta - 1.0);
  } else {
    // The recovered share of the braking power passes the drivetrain
    // backwards: the battery receives eta of it, the rest is heat.
    const double recovered = p.regen_share * -load.wheelPower_W;
    load.batteryTraction_W = -recovered * eta;
    load.drivetrainLoss_W = recovered * (1.0 - eta);
  }
  return load;
}

}  // namespace tmsarch
