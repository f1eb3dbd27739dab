#pragma once

#include <string>
#include <vector>

#include "core/model/Mode.h"
#include "core/model/Project.h"
#include "core/sim/BoundaryChannel.h"
#include "core/sim/CoolantNetwork.h"
#include "core/sim/SparsityBuilder.h"
#include "core/sim/VehicleModel.h"

namespace tmsarch {

// Specific heat of dry air near 0-40 degC, for every air stream.
inline constexpr double kAirCp_J_per_kgK = 1005.0;

// A lumped state a device owns: its name in the time series, its heat
// capacity (0 for a state that is not a temperature) and where it starts.
struct LumpSpec {
  std::string name;
  double capacity_J_per_K = 0;
  double initial = 0;
  double absoluteTolerance = 0;  // 0: the project's temperature tolerance
};

// What every device sees at one evaluation of the right-hand side.
struct DeviceInputs {
  double t = 0;
  double speed_mps = 0;
  VehicleLoad load;
  double ambient_C = 0;
  double solar_W = 0;
  bool driving = true;
  bool charging = false;
  bool cabinOn = true;
};

// Quantities devices report for the outputs and the metrics.
struct DeviceReport {
  double compressor_W = 0;
  double compressorSpeed = 0;
  double condensing_C = 0;
  double evaporating_C = 0;
  double condenser_W = 0;  // into the LCC coolant
  double chiller_W = 0;    // out of the chiller coolant
  double heater_W = 0;
  double batteryJoule_W = 0;
  double cabinHeat_W = 0;    // coolant into cabin air
  double batteryHeat_W = 0;  // coolant into the packs
  double electric_W = 0;     // thermal-system electric load the battery supplies
  double chargePower_W = 0;
};

// Per evaluation: heat into each state (W, or d/dt for a non-thermal state
// times its unit capacity), the boundary flows and the report.
struct DeviceOutputs {
  double* heat = nullptr;
  BoundaryFlows* boundary = nullptr;
  DeviceReport* report = nullptr;
};

// One physical device of the plant (docs/method.md#devices). It owns a slice
// of the state (its lumps, registered at construction), exchanges heat with
// the coolant elements it sits in, and declares the Jacobian structure of
// its own rows. Evaluation must not throw: it runs inside solver callbacks.
class ThermalDevice {
 public:
  virtual ~ThermalDevice() = default;
  // Called when a mode is entered, after the coolant network has its flows.
  virtual void setMode(const ModeConditions& /*conditions*/, const PlantMode& /*mode*/) {}
  virtual void evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const = 0;
  virtual void declareDependencies(SparsityBuilder& sparsity) const = 0;
};

}  // namespace tmsarch
