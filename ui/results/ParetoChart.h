#pragma once

#include <QPointF>
#include <QWidget>
#include <functional>
#include <vector>

#include "core/study/StudyMetrics.h"
#include "ui/results/ParetoRobustnessOverlay.h"

class QComboBox;
class QCustomPlot;
class QCPTextElement;
class QLabel;
class QMouseEvent;
class QPushButton;

namespace tmsarch::ui {

class ArchitectureSelection;
class ChosenFront;
class PremiseBanner;
class StudyResults;

// All architectures in two chosen metrics (each in its sense: a note above
// the plot says which way is better), the exact non-dominated front in green. Both axes fit the
// data with a margin whenever the data or a metric changes; the wheel zooms,
// dragging pans and "Fit" shows everything again. The legend sits below the
// plot, never over a point. Hovering a point names the architecture and its
// two values; clicking it makes it the current architecture everywhere; the
// current architecture chosen elsewhere is ringed in red. A study with a
// robust front adds its error bars and opacities (ParetoRobustnessOverlay).
class ParetoChart : public QWidget {
  Q_OBJECT
 public:
  // `front` is the front over several metrics that the menu of
  // frontAxesButton() chooses; the parallel coordinates mark the same one.
  ParetoChart(StudyResults* results, ArchitectureSelection* selection, ChosenFront* front, QWidget* parent = nullptr);

  void setAxes(StudyMetric x, StudyMetric y);
  // The metrics of the front in more than two objectives marked on the
  // chart whatever its two axes (docs/method.md#pareto); fewer than two: none.
  void setFrontAxes(std::vector<StudyMetric> axes);
  const std::vector<StudyMetric>& frontAxes() const;
  QPushButton* frontAxesButton() const { return frontAxesButton_; }
  std::vector<int> ndFrontRows() const;  // plotted rows on the N-metric front
  // Only rows for which `shown` holds get a point (the brushed ones); all
  // rows when it is empty.
  void setShownRows(std::function<bool(int)> shown);
  QCustomPlot* plot() const { return plot_; }
  QComboBox* xAxisChoice() const { return xChoice_; }
  QComboBox* yAxisChoice() const { return yChoice_; }
  QPushButton* fitButton() const { return fit_; }
  // Both axis ranges around every plotted point with a margin.
  void fitToData();
  // Widget pixel of an architecture's point; nullopt when it has no point.
  std::optional<QPointF> pointPixel(int row) const;
  std::vector<int> plottedRows() const;
  std::vector<int> frontRows() const;
  int highlightedRow() const { return highlighted_; }
  QString hoverText() const;
  QString betterText() const;  // the note above the plot on which way is better
  const ParetoRobustnessOverlay& robustness() const { return robust_; }
  PremiseBanner* premiseBanner() const { return premise_; }

 private:
  void rebuild();
  void highlight(int row);
  int rowNear(const QPointF& pixel) const;
  void mouseMoved(QMouseEvent* event);
  void mousePressed(QMouseEvent* event);

  struct Point {
    int row;
    double x, y;
    bool front;
    bool ndFront;
  };
  void showFrontAxes();

  StudyResults* results_;
  ArchitectureSelection* selection_;
  QComboBox* xChoice_;
  QComboBox* yChoice_;
  QCustomPlot* plot_;
  QLabel* hover_;
  QCPTextElement* better_ = nullptr;
  QPushButton* fit_;
  PremiseBanner* premise_;
  QPushButton* frontAxesButton_;
  ChosenFront* chosenFront_;
  std::vector<Point> points_;
  ParetoRobustnessOverlay robust_;
  int highlighted_ = -1;
  std::function<bool(int)> shown_;
};

}  // namespace tmsarch::ui
