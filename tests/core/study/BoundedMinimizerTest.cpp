// The inner loop's optimiser (docs/method.md#tuning) on functions whose
// minimum is known.

#include <gtest/gtest.h>

#include <cmath>

#include "core/study/BoundedMinimizer.h"

namespace tmsarch {
namespace {

// (x - 0.3)^2 + 2 (y - 31)^2 / 100 on [0.25, 1] x [25, 40]: the minimum is
// inside the box at (0.3, 31).
TEST(BoundedMinimizer, FindsAnInteriorMinimumOfAQuadraticFromACorner) {
  std::vector<std::vector<double>> asked;
  auto f = [&](const std::vector<double>& x) -> std::optional<double> {
    asked.push_back(x);
    return (x[0] - 0.3) * (x[0] - 0.3) + 2 * (x[1] - 31) * (x[1] - 31) / 100;
  };
  const MinimizerResult r = minimizeWithinBounds(f, {0.25, 25}, {1.0, 40}, {1.0, 35});
  EXPECT_NEAR(r.best[0], 0.3, 2e-3);
  EXPECT_NEAR(r.best[1], 31, 2e-2);
  EXPECT_LT(r.bestValue, 1e-5);
  EXPECT_EQ(r.calls, static_cast<int>(asked.size()));
  // The start is asked for first, exactly as given.
  ASSERT_FALSE(asked.empty());
  EXPECT_EQ(asked[0], (std::vector<double>{1.0, 35}));
  // Deterministic: the same points in the same order.
  std::vector<std::vector<double>> again;
  auto g = [&](const std::vector<double>& x) -> std::optional<double> {
    again.push_back(x);
    return (x[0] - 0.3) * (x[0] - 0.3) + 2 * (x[1] - 31) * (x[1] - 31) / 100;
  };
  minimizeWithinBounds(g, {0.25, 25}, {1.0, 40}, {1.0, 35});
  EXPECT_EQ(again, asked);
}

// A minimum beyond the box ends on its bound.
TEST(BoundedMinimizer, AMinimumOutsideTheBoxEndsOnTheBound) {
  auto f = [](const std::vector<double>& x) -> std::optional<double> { return (x[0] - 2) * (x[0] - 2); };
  const MinimizerResult r = minimizeWithinBounds(f, {0.25}, {1.0}, {0.5});
  EXPECT_EQ(r.best[0], 1.0);
  EXPECT_DOUBLE_EQ(r.bestValue, 1.0);
}

// A function that answers nullopt (the budget spent) stops the optimiser at
// once with the best point so far.
TEST(BoundedMinimizer, StopsWhenTheFunctionHasNoMoreBudget) {
  int calls = 0;
  auto f = [&](const std::vector<double>& x) -> std::optional<double> {
    if (++calls > 5) return std::nullopt;
    return std::abs(x[0] - 0.6);
  };
  const MinimizerResult r = minimizeWithinBounds(f, {0.0}, {1.0}, {0.2});
  EXPECT_EQ(r.calls, 6);
  EXPECT_EQ(r.stop, "budget spent");
  EXPECT_LE(r.bestValue, 0.4);
}

}  // namespace
}  // namespace tmsarch
