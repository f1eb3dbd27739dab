#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace tmsarch {

// A point in a two-objective space; both objectives are minimised. A point
// with an unset coordinate takes no part (never on the front, rank -1).
struct ObjectivePoint {
  std::optional<double> x;
  std::optional<double> y;
};

// Exact non-dominated sorting. p dominates q when p is no worse in both and
// strictly better in at least one; equal points do not dominate each other,
// so duplicates share a rank (and are both on the front). Rank 0 is the
// Pareto front. O(n log n) per front via a sweep on x.
std::vector<int> paretoRanks(const std::vector<ObjectivePoint>& points);
std::vector<bool> paretoFront(const std::vector<ObjectivePoint>& points);

bool dominates(double px, double py, double qx, double qy);

}  // namespace tmsarch
