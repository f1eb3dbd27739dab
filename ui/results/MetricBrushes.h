#pragma once

#include <QObject>
#include <QString>
#include <optional>
#include <vector>

#include "core/model/MetricBrush.h"
#include "core/study/StudyMetrics.h"

namespace tmsarch::ui {

class StudyResults;

// The ranges brushed on the parallel-coordinates axes
// (docs/method.md#exploring-the-metrics), at most one per metric. An
// architecture passes when its value of every brushed metric lies in the
// range (the brushes AND together); one without a value of a brushed metric
// does not pass. The table, the Pareto chart, the comparison, the
// explanation and the export all ask passes().
class MetricBrushes : public QObject {
  Q_OBJECT
 public:
  struct Range {
    StudyMetric metric;
    double min;
    double max;
    bool operator==(const Range&) const = default;
  };

  explicit MetricBrushes(StudyResults* results, QObject* parent = nullptr);

  const std::vector<Range>& ranges() const { return ranges_; }
  bool active() const { return !ranges_.empty(); }
  std::optional<Range> range(StudyMetric metric) const;
  // Sets (or replaces) the range on `metric`; min and max in either order.
  void set(StudyMetric metric, double a, double b);
  void clear(StudyMetric metric);
  void clearAll();

  bool passes(int row) const;
  std::vector<int> passingRows() const;  // in row order

  // As the project file holds them (metric keys); a brush on an unknown key
  // is left out (the project's diagnostics name it).
  std::vector<MetricBrush> toProject() const;
  void setFromProject(const std::vector<MetricBrush>& brushes);

  // "objective 0.12 – 0.34; weighted energy 1.2 – 1.5 kWh", empty when none.
  QString summary() const;
  static QString rangeText(const Range& r);

 signals:
  void changed();

 private:
  void replace(std::vector<Range> ranges);

  StudyResults* results_;
  std::vector<Range> ranges_;
};

}  // namespace tmsarch::ui
