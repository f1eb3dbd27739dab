#include "core/sim/devices/Drivetrain.h"

namespace tmsarch {

Drivetrain::Parameters Drivetrain::Parameters::of(const Component& c) {
  Parameters p;
  p.motorCapacity_J_per_K = c.param("motor_J_per_K");
  p.controllerCapacity_J_per_K = c.param("controller_J_per_K");
  p.motorShare = c.param("motor_loss_share");
  p.controllerShare = c.param("controller_loss_share");
  p.motorUa_W_per_K = c.param("motor_ua_W_per_K");
  p.controllerUa_W_per_K = c.param("controller_ua_W_per_K");
  p.motorAmbientUa_W_per_K = c.param("motor_ambient_ua_W_per_K");
  p.controllerAmbientUa_W_per_K = c.param("controller_ambient_ua_W_per_K");
  return p;
}

Drivetrain::Drivetrain(const Parameters& p, double lossShare, const CoolantNetwork& coolant, int element,
                       double initial_C, StateRegistry& states)
    : p_(p), lossShare_(lossShare), coolant_(coolant), element_(element) {
  motor_ = states.add({"drivetrain.motor", p.motorCapacity_J_per_K, initial_C, 0});
  states.add({"drivetrain.controller", p.controllerCapacity_J_per_K, initial_C, 0});
}

void Drivetrain::evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const {
  const double loss = in.load.drivetrainLoss_W * lossShare_;
  const double tm = y[motor_], tc = y[motor_ + 1];
  // A well-mixed jacket: each lump exchanges with the element's coolant.
  const double tEl = element_ >= 0 ? y[coolant_.firstCell(element_)] : tm;
  const double qm = element_ >= 0 ? p_.motorUa_W_per_K * (tm - tEl) : 0.0;
  const double qc = element_ >= 0 ? p_.controllerUa_W_per_K * (tc - tEl) : 0.0;
  const double am = p_.motorAmbientUa_W_per_K * (in.ambient_C - tm);
  const double ac = p_.controllerAmbientUa_W_per_K * (in.ambient_C - tc);
  out.heat[motor_] += loss * p_.motorShare - qm + am;
  out.heat[motor_ + 1] += loss * p_.controllerShare - qc + ac;
  if (element_ >= 0) out.heat[coolant_.firstCell(element_)] += qm + qc;
  (*out.boundary)[static_cast<int>(BoundaryChannel::DrivetrainLoss)] += loss * (p_.motorShare + p_.controllerShare);
  (*out.boundary)[static_cast<int>(BoundaryChannel::DrivetrainAmbient)] += am + ac;
}

void Drivetrain::declareDependencies(SparsityBuilder& s) const {
  s.add(motor_, motor_);
  s.add(motor_ + 1, motor_ + 1);
  if (element_ < 0) return;
  const int cell = coolant_.firstCell(element_);
  s.addAll(std::vector<int>{motor_, motor_ + 1, cell}, std::vector<int>{motor_, motor_ + 1, cell});
}

}  // namespace tmsarch
