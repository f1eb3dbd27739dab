#pragma once

#include "core/model/Component.h"
#include "core/sim/devices/StateRegistry.h"

namespace tmsarch {

// A generic heat source with a thermal mass (power electronics, an on-board
// charger): constant heat while the vehicle drives or charges, exchanged
// with its jacket's coolant.
class HeatSource : public ThermalDevice {
 public:
  HeatSource(double heat_W, double capacity_J_per_K, double ua_W_per_K, const CoolantNetwork& coolant, int element,
             double initial_C, StateRegistry& states);

  void evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const override;
  void declareDependencies(SparsityBuilder& sparsity) const override;

 private:
  double heat_, ua_;
  const CoolantNetwork& coolant_;
  int element_, state_;
};

}  // namespace tmsarch
