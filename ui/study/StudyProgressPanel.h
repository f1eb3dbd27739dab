#pragma once

#include <QString>
#include <QWidget>
#include <map>

class QLabel;
class QProgressBar;
class QPushButton;
class QGridLayout;

namespace tmsarch::ui {

// One progress bar per pipeline stage (enumerate, valves + verify,
// simulate, Pareto) with counts and the item being worked on, and the
// cancel button.
class StudyProgressPanel : public QWidget {
  Q_OBJECT
 public:
  explicit StudyProgressPanel(QWidget* parent = nullptr);

  void reset();
  void setStageProgress(const QString& stage, qint64 done, qint64 total, const QString& detail);
  void setRunning(bool running);
  void setStatus(const QString& text);
  QProgressBar* bar(const QString& stage) const;  // nullptr for a stage never seen
  QPushButton* cancelButton() const { return cancel_; }
  QString status() const;

 signals:
  void cancelRequested();

 private:
  QProgressBar* ensureBar(const QString& stage);

  QGridLayout* grid_;
  std::map<QString, QProgressBar*> bars_;
  std::map<QString, QLabel*> details_;
  QPushButton* cancel_;
  QLabel* status_;
};

}  // namespace tmsarch::ui
