#pragma once

#include <QWidget>
#include <vector>

class QComboBox;
class QCustomPlot;
class QCPAxisRect;
class QLabel;

namespace tmsarch {
struct TimeSeries;
}

namespace tmsarch::ui {

class ArchitectureSelection;
class StudyResults;

// Time series of the current architecture in one scenario: a chosen group
// of signals above (temperatures, the heat pump's refrigerant and exchanger
// temperatures, or heat flows), electric powers below on the same time
// axis, the active mode as a coloured band, the legend in a row of its own
// under the plots; a second architecture can be overlaid (dashed).
class TimeSeriesPanel : public QWidget {
  Q_OBJECT
 public:
  TimeSeriesPanel(StudyResults* results, ArchitectureSelection* selection, QWidget* parent = nullptr);

  QComboBox* scenarioChoice() const { return scenario_; }
  QComboBox* compareChoice() const { return compare_; }
  // Temperatures, heat pump (T_c, T_e and the exchanger outlets) or heat flows.
  QComboBox* signalChoice() const { return signals_; }
  QCustomPlot* plot() const { return plot_; }
  int modeBandCount() const { return modeBands_; }
  // Names of the graphs drawn ("cabin", "battery", ...; with a comparison
  // each carries its architecture: "cabin (arch-001)", "cabin (arch-002)").
  QStringList graphNames() const;

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  // As many legend columns as the widest entry allows in the plot's width,
  // so that the legend takes as few rows as it can.
  void fitLegend();
  void fillChoices();
  void redraw();
  void plotSeries(const TimeSeries& series, const QString& suffix, bool dashed, bool bands);

  StudyResults* results_;
  ArchitectureSelection* selection_;
  QComboBox* scenario_;
  QComboBox* compare_;
  QComboBox* signals_;
  QCustomPlot* plot_;
  QCPAxisRect* powerRect_ = nullptr;
  QLabel* message_;
  int modeBands_ = 0;
};

}  // namespace tmsarch::ui
