#include "core/study/BoundedMinimizer.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace tmsarch {
namespace {

struct Problem {
  const std::function<std::optional<double>(const std::vector<double>&)>* f = nullptr;
  const std::vector<double>* lower = nullptr;
  const std::vector<double>* upper = nullptr;
  const std::vector<double>* start = nullptr;
  std::vector<double> startScaled;
  nlopt_opt opt = nullptr;
  MinimizerResult result;
  bool haveBest = false;
  bool spent = false;
};

// Scaled coordinate u in [0, 1] to the caller's x. The start maps back to
// itself exactly, which scaling there and back need not do, so that the
// caller recognises the point it already knows.
std::vector<double> unscale(const Problem& p, const double* u, unsigned n) {
  std::vector<double> x(n);
  for (unsigned i = 0; i < n; ++i) {
    const double lo = (*p.lower)[i], hi = (*p.upper)[i];
    x[i] = u[i] == p.startScaled[i] ? (*p.start)[i] : std::clamp(lo + u[i] * (hi - lo), lo, hi);
  }
  return x;
}

double objective(unsigned n, const double* u, double* /*gradient*/, void* data) {
  auto& p = *static_cast<Problem*>(data);
  ++p.result.calls;
  const std::vector<double> x = unscale(p, u, n);
  const std::optional<double> value = (*p.f)(x);
  if (!value) {
    p.spent = true;
    nlopt_force_stop(p.opt);
    return std::numeric_limits<double>::max();
  }
  // Strictly better only, so that of equal values the earliest point stays
  // (the nominal, which is asked for first).
  if (!p.haveBest || *value < p.result.bestValue) {
    p.haveBest = true;
    p.result.best = x;
    p.result.bestValue = *value;
  }
  return *value;
}

const char* stopText(nlopt_result r) {
  switch (r) {
    case NLOPT_XTOL_REACHED: return "converged (step below the tolerance)";
    case NLOPT_FTOL_REACHED: return "converged (objective change below the tolerance)";
    case NLOPT_MAXEVAL_REACHED: return "budget spent";
    case NLOPT_ROUNDOFF_LIMITED: return "stopped by round-off";
    case NLOPT_SUCCESS: return "converged";
    default: return "stopped";
  }
}

}  // namespace

MinimizerResult minimizeWithinBounds(const std::function<std::optional<double>(const std::vector<double>&)>& f,
                                     const std::vector<double>& lower, const std::vector<double>& upper,
                                     const std::vector<double>& start, const MinimizerOptions& options) {
  const auto n = static_cast<unsigned>(start.size());
  if (lower.size() != n || upper.size() != n) throw std::invalid_argument("minimizeWithinBounds: sizes differ");
  Problem p;
  p.f = &f;
  p.lower = &lower;
  p.upper = &upper;
  p.start = &start;
  std::vector<double> u(n), lo(n, 0.0), hi(n, 1.0), step(n, options.initialStep);
  for (unsigned i = 0; i < n; ++i) u[i] = std::clamp((start[i] - lower[i]) / (upper[i] - lower[i]), 0.0, 1.0);
  p.startScaled = u;
  std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> opt(nlopt_create(NLOPT_LN_BOBYQA, n), &nlopt_destroy);
  if (!opt) throw std::runtime_error("NLopt could not create a BOBYQA optimiser");
  p.opt = opt.get();
  nlopt_set_lower_bounds(p.opt, lo.data());
  nlopt_set_upper_bounds(p.opt, hi.data());
  nlopt_set_min_objective(p.opt, objective, &p);
  nlopt_set_initial_step(p.opt, step.data());
  nlopt_set_xtol_abs1(p.opt, options.xTolerance);
  double value = 0;
  const nlopt_result r = nlopt_optimize(p.opt, u.data(), &value);
  p.result.stop = p.spent ? "budget spent" : r < 0 && r != NLOPT_FORCED_STOP ? "failed" : stopText(r);
  if (!p.haveBest) {
    p.result.best = start;
    p.result.bestValue = std::numeric_limits<double>::max();
  }
  return p.result;
}

}  // namespace tmsarch
