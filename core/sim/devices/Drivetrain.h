#pragma once

#include "core/model/Component.h"
#include "core/sim/devices/StateRegistry.h"

namespace tmsarch {

// Motors with gearbox, and the motor controller (docs/method.md#drivetrain):
// two lumps sharing the drivetrain losses, each with a UA to the coolant
// in the jacket and a small UA to ambient.
class Drivetrain : public ThermalDevice {
 public:
  struct Parameters {
    double motorCapacity_J_per_K = 0, controllerCapacity_J_per_K = 0;
    double motorShare = 0, controllerShare = 0;
    double motorUa_W_per_K = 0, controllerUa_W_per_K = 0;
    double motorAmbientUa_W_per_K = 0, controllerAmbientUa_W_per_K = 0;
    static Parameters of(const Component& c);
  };

  // lossShare: this drivetrain's share of the vehicle's drivetrain losses.
  Drivetrain(const Parameters& p, double lossShare, const CoolantNetwork& coolant, int element, double initial_C,
             StateRegistry& states);

  void evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const override;
  void declareDependencies(SparsityBuilder& sparsity) const override;
  int motorState() const { return motor_; }
  int controllerState() const { return motor_ + 1; }

 private:
  Parameters p_;
  double lossShare_;
  const CoolantNetwork& coolant_;
  int element_;
  int motor_;
};

}  // namespace tmsarch
