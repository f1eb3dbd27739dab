#pragma once

#include <vector>

#include "core/hydraulics/HydraulicSolver.h"
#include "core/sim/devices/StateRegistry.h"

namespace tmsarch {

// The electric pumps (docs/method.md#pumps): their hydraulic work
// (pressure rise x flow) ends as heat in the coolant by friction around the
// loop, lumped into the pump's element; the rest of the electric power is
// lost to air in the motor. Constant within a mode.
class PumpWork : public ThermalDevice {
 public:
  PumpWork(const Project& project, const PlantNetwork& plant, const CoolantNetwork& coolant);

  // The mode's pump powers, from its hydraulic solution.
  void setHydraulics(const HydraulicSolution& hydraulics);
  void evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const override;
  void declareDependencies(SparsityBuilder& sparsity) const override;

  double electric_W() const { return electric_; }
  double hydraulic_W() const;

 private:
  const Project& project_;
  const PlantNetwork& plant_;
  const CoolantNetwork& coolant_;
  std::vector<std::pair<int, double>> heatIntoCell_;  // cell, W
  double electric_ = 0;
};

}  // namespace tmsarch
