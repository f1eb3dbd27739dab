#pragma once

#include <QObject>
#include <vector>

#include "core/study/StudyMetrics.h"

namespace tmsarch::ui {

class StudyResults;

// The front over several metrics at once that the user chose in the Pareto
// chart (docs/method.md#pareto): its metrics and its members among the shown
// study's architectures. The Pareto chart and the parallel coordinates both
// mark it, so it is chosen and computed in one place (core's
// paretoFrontOverN, which sorts by paretoRanksN). The members are computed
// when first asked for after the study or the metrics change, so a running
// study does not sort once per arriving architecture and per reader.
class ChosenFront : public QObject {
  Q_OBJECT
 public:
  explicit ChosenFront(StudyResults* results, QObject* parent = nullptr);

  const std::vector<StudyMetric>& axes() const { return axes_; }
  // Fewer than two metrics make no front over several: no member.
  void setAxes(std::vector<StudyMetric> axes);
  bool isMember(int row) const;
  std::vector<int> memberRows() const;

 signals:
  void axesChanged();

 private:
  const std::vector<bool>& members() const;

  StudyResults* results_;
  std::vector<StudyMetric> axes_;
  mutable std::vector<bool> members_;
  mutable bool stale_ = true;
};

}  // namespace tmsarch::ui
