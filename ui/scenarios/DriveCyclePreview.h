#pragma once

#include <QWidget>

class QCustomPlot;
class QLabel;

namespace tmsarch {
struct DriveCycle;
}

namespace tmsarch::ui {

// Speed trace of a drive cycle with its statistics (duration, distance,
// mean and maximum speed, maximum acceleration, stops).
class DriveCyclePreview : public QWidget {
  Q_OBJECT
 public:
  explicit DriveCyclePreview(QWidget* parent = nullptr);
  void showCycle(const DriveCycle& cycle);
  void showMessage(const QString& message);  // no cycle to show, and why
  QCustomPlot* plot() const { return plot_; }
  QString statsText() const;

 private:
  QCustomPlot* plot_;
  QLabel* stats_;
};

}  // namespace tmsarch::ui
