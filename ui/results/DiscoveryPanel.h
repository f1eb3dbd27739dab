#pragma once

#include <QString>
#include <QWidget>

class QCustomPlot;
class QCPItemStraightLine;
class QLabel;

namespace tmsarch::ui {

class StudyResults;

// The enumeration's discovery curve (unique architectures over the
// sequences explored) with the Chao1 coverage estimate drawn as a level
// line and said in a sentence under it (docs/method.md#enumeration): how
// much of what the branching policy can reach the sample has seen. Empty
// until a study has finished.
class DiscoveryPanel : public QWidget {
  Q_OBJECT
 public:
  explicit DiscoveryPanel(StudyResults* results, QWidget* parent = nullptr);

  QCustomPlot* plot() const { return plot_; }
  QString coverageText() const;
  bool estimateShown() const;  // the level line of the estimate is drawn

 private:
  void rebuild();

  StudyResults* results_;
  QCustomPlot* plot_;
  QCPItemStraightLine* estimate_;
  QLabel* coverage_;
};

}  // namespace tmsarch::ui
