#pragma once

#include <functional>
#include <string>
#include <vector>

namespace tmsarch {

// CVODE (BDF, Newton, dense direct linear solver with a difference-quotient
// Jacobian) behind a small interface: advance to the next sample time with
// the stop time set there, so that inputs that change at samples are never
// stepped across; reinitialise after a mode switch.
class CvodeIntegrator {
 public:
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;

  CvodeIntegrator(int size, Rhs rhs, double relativeTolerance, const std::vector<double>& absoluteTolerance);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Starts (or restarts after a discontinuity) at t0 from y0.
  bool start(double t0, const double* y0, std::string* error);
  // Integrates to tout; y receives the state there.
  bool advance(double tout, double* y, std::string* error);

  long rhsEvaluations() const;  // including those of the difference-quotient Jacobian
  long steps() const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace tmsarch
