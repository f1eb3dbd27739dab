#pragma once

#include <QFrame>
#include <QString>

class QLabel;
class QToolButton;

namespace tmsarch::ui {

class StudyResults;

// Above the Pareto chart: the objective the front is ranked by and, for its
// scenarios, how many architectures reached each target
// (docs/method.md#premise). When some architecture misses a target the
// objective does not count, the banner says so with the numbers and turns
// into a warning. A tuned study adds which architectures entered or left
// the front (docs/method.md#tuning). The chart needs the panel's height, so
// the banner shows one summary line, numbers in words, and "Details" unfolds
// every target's tally (also the summary's tooltip). Hidden until a study
// has finished.
class PremiseBanner : public QFrame {
  Q_OBJECT
 public:
  explicit PremiseBanner(StudyResults* results, QWidget* parent = nullptr);
  // The summary and every detail line, unfolded or not.
  QString text() const;
  QString summary() const;
  QString details() const;
  bool isWarning() const { return warning_; }
  QToolButton* detailsButton() const { return more_; }
  bool detailsShown() const;

 private:
  void refresh();

  StudyResults* results_;
  QLabel* summary_;
  QLabel* details_;
  QToolButton* more_;
  bool warning_ = false;
};

}  // namespace tmsarch::ui
