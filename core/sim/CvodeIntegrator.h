#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/sim/SparsityBuilder.h"

namespace tmsarch {

// CVODE (BDF, Newton) behind a small interface: advance to the next sample
// time with the stop time set there, so that inputs that change at samples
// are never stepped across; restart after a mode switch.
//
// Linear solver: dense with CVODE's difference-quotient Jacobian, or, after
// setSparsity(), KLU with a difference-quotient Jacobian over column groups
// that share no row (Curtis-Powell-Reid colouring), which costs a handful
// of right-hand-side evaluations instead of one per state.
class CvodeIntegrator {
 public:
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;

  CvodeIntegrator(int size, Rhs rhs, double relativeTolerance, const std::vector<double>& absoluteTolerance);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Takes effect at the next start(). Diagonal entries are added.
  void setSparsity(const SparsityPattern& pattern);
  // Starts (or restarts after a discontinuity) at t0 from y0.
  bool start(double t0, const double* y0, std::string* error);
  // Integrates to tout; y receives the state there.
  bool advance(double tout, double* y, std::string* error);

  long rhsEvaluations() const;  // including those of the difference-quotient Jacobians
  long steps() const;
  int colours() const;               // column groups of the sparse Jacobian (0 when dense)
  long jacobianEvaluations() const;  // coloured difference-quotient Jacobians evaluated

  struct Impl;

 private:
  static void release(Impl* impl);
  Impl* impl_;
};

// Rows each state influences, found by perturbing one state at a time by 1 K
// from each of the given base points: a row whose value changes by more than
// round-off (1e-9 of its size) depends on that column. Round-off changes are
// not dependencies: the heat pump's search starts from its last point, so
// every row it feeds may move by a few ulps whatever was perturbed. Rows
// from `firstIgnoredRow` on are left out (integrals that feed back into
// nothing).
SparsityPattern detectSparsity(const CvodeIntegrator::Rhs& rhs, double t,
                               const std::vector<std::vector<double>>& basePoints, int firstIgnoredRow);

}  // namespace tmsarch
