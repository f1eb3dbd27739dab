#pragma once

#include <QWidget>
#include <optional>
#include <vector>

#include "core/study/StudyMetrics.h"

namespace tmsarch::ui {

class ArchitectureSelection;
class ChosenFront;
class MetricBrushes;
class StudyResults;

// Every metric of the study on its own vertical axis, lower values at the
// bottom (a metric better higher says so in its title), one polyline per architecture; the Pareto ones
// green, the members of the front over the metrics chosen in the Pareto chart (ChosenFront) dashed,
// those outside the brushes faint (docs/method.md#exploring-the-metrics).
// Dragging vertically on an axis brushes a range, dragging inside a brush
// moves it, a click on the axis off the brush clears it. The brushed range is
// written under its axis with the unit. brushEdited() tells when a drag or a
// click has ended, so that the range can be recorded once, not per pixel.
class ParallelCoordinatesView : public QWidget {
  Q_OBJECT
 public:
  ParallelCoordinatesView(StudyResults* results, MetricBrushes* brushes, ArchitectureSelection* selection,
                          ChosenFront* front, QWidget* parent = nullptr);

  // Rows on the front over the chosen metrics together, drawn dashed
  // (docs/method.md#pareto).
  std::vector<int> ndFrontRows() const;

  const std::vector<StudyMetric>& axes() const { return axes_; }
  // Widget x of an axis, and the widget y of a value on it (nullopt when the
  // axis has no data).
  double axisX(int axis) const;
  std::optional<double> valueY(int axis, double value) const;
  std::optional<double> valueAt(int axis, double y) const;  // inverse of valueY
  // Data range of an axis over every architecture with a value.
  std::optional<std::pair<double, double>> axisRange(int axis) const;
  // Text under an axis: its brushed range with the unit, empty when none.
  QString brushText(int axis) const;

  // An axis title in words: the metric, its unit, and which way is better
  // when that is not lower.
  QString axisTitle(int axis) const;

  // Wide enough that every axis title stays readable (the panel scrolls
  // sideways when it is narrower).
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  void brushEdited();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  void recomputeRanges();
  int axisNear(double x) const;
  double plotTop() const;
  double plotBottom() const;

  enum class Drag { None, Create, Move };

  StudyResults* results_;
  MetricBrushes* brushes_;
  ArchitectureSelection* selection_;
  ChosenFront* front_;
  std::vector<StudyMetric> axes_;
  std::vector<std::optional<std::pair<double, double>>> ranges_;
  Drag drag_ = Drag::None;
  int dragAxis_ = -1;
  double pressY_ = 0;
  double moved_ = 0;                  // largest distance from the press, px
  double moveMin_ = 0, moveMax_ = 0;  // the brush being moved, at the press
};

}  // namespace tmsarch::ui
