#pragma once

#include <vector>

#include "core/study/Pareto.h"
#include "core/study/Robustness.h"

namespace tmsarch {

// The robust front's aggregation (docs/method.md#robust-front).
// `samples[k][i]` is architecture i's (complexity, objective) in parameter
// sample k; every sample holds the same architectures in the same order. A
// point without an objective is never on that sample's front. Returns one
// Robustness per architecture.
std::vector<Robustness> aggregateRobustness(const std::vector<std::vector<ObjectivePoint>>& samples);

// Percentile q (0..100) of ascending `sorted` values, interpolated linearly
// between the order statistics at ranks q/100 x (n - 1); `sorted` not empty.
double percentileOfSorted(const std::vector<double>& sorted, double q);

}  // namespace tmsarch
