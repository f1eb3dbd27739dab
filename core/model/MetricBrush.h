#pragma once

#include <string>

namespace tmsarch {

// A range brushed on one axis of the parallel-coordinates view
// (docs/method.md#exploring-the-metrics): the architectures whose value of
// `metric` (a StudyMetric key such as "objective") lies in [min, max]. Saved
// with the project so that a selection can be reopened and shared.
struct MetricBrush {
  std::string metric;
  double min = 0;
  double max = 0;
  bool operator==(const MetricBrush&) const = default;
};

}  // namespace tmsarch
