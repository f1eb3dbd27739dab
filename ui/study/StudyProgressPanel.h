#pragma once

#include <QElapsedTimer>
#include <QString>
#include <QWidget>
#include <map>

class QLabel;
class QProgressBar;
class QPushButton;
class QGridLayout;
class QTimer;

namespace tmsarch::ui {

// One progress bar per pipeline stage (enumerate, valves + verify,
// simulate, Pareto, and the robust front and tuning when a study has them)
// with counts and the item being worked on (tuning: the architecture just
// tuned and its gain), and the
// cancel button, the time a running study has taken and an estimate of the
// time it still needs (from the pace of the simulation, most of its work).
class StudyProgressPanel : public QWidget {
  Q_OBJECT
 public:
  explicit StudyProgressPanel(QWidget* parent = nullptr);

  void reset();
  void setStageProgress(const QString& stage, qint64 done, qint64 total, const QString& detail);
  void setRunning(bool running);
  void setStatus(const QString& text);
  QProgressBar* bar(const QString& stage) const;  // nullptr for a stage never seen
  QString detail(const QString& stage) const;     // the item a stage last reported
  QPushButton* cancelButton() const { return cancel_; }
  // "Show Results", offered when a study has finished with results.
  QPushButton* showResultsButton() const { return showResults_; }
  void offerResults(bool offer);
  QString status() const;
  QString timeText() const;
  // "0:07", "1:02:03".
  static QString formatDuration(qint64 seconds);

 signals:
  void cancelRequested();
  void showResultsRequested();

 private:
  QProgressBar* ensureBar(const QString& stage);

  QGridLayout* grid_;
  std::map<QString, QProgressBar*> bars_;
  std::map<QString, QLabel*> details_;
  QPushButton* cancel_;
  QPushButton* showResults_;
  QLabel* status_;
  QLabel* time_;
  QTimer* tick_;
  QElapsedTimer clock_;
  bool running_ = false;
  // The simulating stage being timed (screen, simulate, the robust front or tuning:
  // nearly all of a study's time), when it reported first, how far it is.
  QString timedStage_;
  qint64 simulateStart_ms_ = -1;
  double simulateFraction_ = 0;
  void updateTime();
};

}  // namespace tmsarch::ui
