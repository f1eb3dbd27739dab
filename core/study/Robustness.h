#pragma once

#include <optional>

namespace tmsarch {

// How an architecture fares over the parameter samples of the robust front
// (docs/method.md#robust-front).
struct Robustness {
  int samples = 0;         // parameter samples drawn
  int onFront = 0;         // samples in which it was on the front over (complexity, objective)
  double probability = 0;  // onFront / samples: P(Pareto)
  int withObjective = 0;   // samples in which its objective scenarios all ran
  // Objective over the samples that have one: mean, population standard
  // deviation and the 5th and 95th percentiles (linear interpolation between
  // order statistics); unset when no sample has an objective.
  std::optional<double> mean;
  std::optional<double> stdDev;
  std::optional<double> p5;
  std::optional<double> p95;
  bool operator==(const Robustness&) const = default;
};

}  // namespace tmsarch
