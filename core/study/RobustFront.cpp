#include "core/study/RobustFront.h"

#include <algorithm>
#include <cmath>

namespace tmsarch {

double percentileOfSorted(const std::vector<double>& sorted, double q) {
  const double rank = q / 100.0 * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double t = rank - static_cast<double>(lo);
  return sorted[lo] + t * (sorted[hi] - sorted[lo]);
}

std::vector<Robustness> aggregateRobustness(const std::vector<std::vector<ObjectivePoint>>& samples) {
  const std::size_t n = samples.empty() ? 0 : samples.front().size();
  std::vector<Robustness> out(n);
  std::vector<std::vector<double>> objectives(n);
  for (const auto& points : samples) {
    const std::vector<bool> front = paretoFront(points);
    for (std::size_t i = 0; i < n; ++i) {
      if (front[i]) ++out[i].onFront;
      if (points[i].y && std::isfinite(*points[i].y)) objectives[i].push_back(*points[i].y);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    Robustness& r = out[i];
    r.samples = static_cast<int>(samples.size());
    r.probability = r.samples > 0 ? double(r.onFront) / r.samples : 0.0;
    std::vector<double>& v = objectives[i];
    r.withObjective = static_cast<int>(v.size());
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    // Summed in ascending order, so the figures do not depend on scheduling;
    // equal values give their value and 0 exactly, not a rounded sum.
    double mean = v.front(), squares = 0;
    if (v.front() != v.back()) {
      double sum = 0;
      for (double y : v) sum += y;
      mean = sum / double(v.size());
      for (double y : v) squares += (y - mean) * (y - mean);
    }
    r.mean = mean;
    r.stdDev = std::sqrt(squares / double(v.size()));
    r.p5 = percentileOfSorted(v, 5);
    r.p95 = percentileOfSorted(v, 95);
  }
  return out;
}

}  // namespace tmsarch
