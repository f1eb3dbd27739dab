#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tmsarch {

// Stopping rule and first step of the inner loop's optimiser
// (docs/method.md#tuning), in coordinates scaled to [0, 1] per quantity.
struct MinimizerOptions {
  // BOBYQA's first trust-region radius: a quarter of each range, so that the
  // first quadratic model spans the box the optimum may lie anywhere in
  // (BOBYQA needs at most half the smallest range).
  double initialStep = 0.25;
  // Converged when a step changes every quantity by less than this share of
  // its range: a thousandth of a pump's head range is far below what a
  // pump's speed control holds.
  double xTolerance = 1e-3;
};

struct MinimizerResult {
  std::vector<double> best;  // in the caller's coordinates
  double bestValue = 0;
  int calls = 0;     // calls of the function, whatever it answered
  std::string stop;  // why the optimiser stopped, in words
};

// Minimises f over the box [lower, upper] from `start` with NLopt's BOBYQA
// (Powell's bound-constrained quadratic-model method, no derivatives). f
// answers nullopt when it may not evaluate any more (the budget is spent);
// the optimiser then stops with the best point so far. Deterministic: the
// points asked for depend only on the values f returned.
MinimizerResult minimizeWithinBounds(const std::function<std::optional<double>(const std::vector<double>&)>& f,
                                     const std::vector<double>& lower, const std::vector<double>& upper,
                                     const std::vector<double>& start, const MinimizerOptions& options = {});

}  // namespace tmsarch
