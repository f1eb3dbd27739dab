#pragma once

#include "core/model/Component.h"
#include "core/sim/devices/StateRegistry.h"

namespace tmsarch {

// An electric coolant heater (PTC): its controller sets a share of the
// rated power each sample (docs/method.md#control); it heats only while its
// group is active and coolant flows through it.
class Heater : public ThermalDevice {
 public:
  Heater(double rating_W, double outletSetpoint_C, const CoolantNetwork& coolant, int component, int element);

  void setMode(const ModeConditions& conditions, const PlantMode& mode) override;
  void evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const override;
  void declareDependencies(SparsityBuilder& sparsity) const override;

  bool available() const { return active_ && element_ >= 0 && coolant_.flowing(element_); }
  void setDuty(double duty) { duty_ = duty; }
  double outletSetpoint_C() const { return setpoint_; }
  int element() const { return element_; }
  double power_W() const { return available() ? duty_ * rating_ : 0.0; }

 private:
  double rating_, setpoint_;
  const CoolantNetwork& coolant_;
  int component_, element_;
  bool active_ = false;
  double duty_ = 0;
};

}  // namespace tmsarch
