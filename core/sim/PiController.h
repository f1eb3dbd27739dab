#pragma once

#include <algorithm>

namespace tmsarch {

// Discrete PI controller with output limits [0, 1] and conditional
// integration as anti-windup: the integral does not grow while the output is
// saturated in the direction of the error, nor while the actuator is
// unavailable.
class PiController {
 public:
  PiController(double kp, double ti_s) : kp_(kp), ti_(ti_s) {}

  double update(double error, double dt, bool actuatorAvailable) {
    const double unsaturated = kp_ * error + integral_;
    const bool pushingHigh = unsaturated >= 1.0 && error > 0;
    const bool pushingLow = unsaturated <= 0.0 && error < 0;
    if (actuatorAvailable && !pushingHigh && !pushingLow && ti_ > 0) integral_ += kp_ * error * dt / ti_;
    integral_ = std::clamp(integral_, 0.0, 1.0);
    return actuatorAvailable ? std::clamp(kp_ * error + integral_, 0.0, 1.0) : 0.0;
  }
  void reset() { integral_ = 0; }
  double integral() const { return integral_; }

 private:
  double kp_, ti_;
  double integral_ = 0;
};

}  // namespace tmsarch
