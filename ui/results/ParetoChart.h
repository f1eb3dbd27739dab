#pragma once

#include <QPointF>
#include <QStringList>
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
class QCPItemLine;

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
// A tuned study (docs/method.md#tuning) adds, when the vertical axis is the
// objective, each tuned architecture's tuned objective as a triangle joined
// to its nominal point, and, over complexity factor, the tuned front.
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
  // Tuned architectures with a tuned point (vertical axis: the objective),
  // the point's widget pixel and value, and the rows on the tuned front.
  std::vector<int> tunedRows() const;
  std::optional<QPointF> tunedPointPixel(int row) const;
  std::optional<double> tunedValue(int row) const;
  std::vector<int> tunedFrontRows() const;
  // The legend's entries and where each is drawn, in plot pixels.
  QStringList legendEntries() const;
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
  void showTuning(bool objectiveAxis, bool overComplexity);
  // As many legend entries per row as the plot's width holds.
  void fitLegend();
  bool eventFilter(QObject* watched, QEvent* event) override;

  struct Point {
    int row;
    double x, y;
    bool front;
    bool ndFront;
  };
  struct TunedPoint {
    int row;
    double x, y;
    bool front;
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
  std::vector<TunedPoint> tuned_;
  std::vector<QCPItemLine*> tunedLinks_;
  ParetoRobustnessOverlay robust_;
  int highlighted_ = -1;
  std::function<bool(int)> shown_;
};

}  // namespace tmsarch::ui
