#pragma once

#include <QWidget>
#include <vector>

#include "core/study/FrontSteps.h"

class QLabel;
class QTableWidget;

namespace tmsarch::ui {

class ArchitectureSelection;
class StudyResults;

// What each step up the front over (complexity factor, objective) buys
// (docs/method.md#pareto): one row per step from a front member to the next
// more complex one, with the valves and junctions it adds, the objective it
// gains and the gain per added part, as core's frontSteps gives them. A
// click on a row selects the step's more complex architecture everywhere;
// the row of the current architecture is marked when another panel selects it.
class FrontStepsPanel : public QWidget {
  Q_OBJECT
 public:
  enum Column { From, To, AddedParts, Gain, GainPerPart, ColumnCount };

  FrontStepsPanel(StudyResults* results, ArchitectureSelection* selection, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }
  const std::vector<FrontStep>& steps() const { return steps_; }
  QString summaryText() const;

 private:
  void rebuild();
  void followSelection(int row);

  StudyResults* results_;
  ArchitectureSelection* selection_;
  QTableWidget* table_;
  QLabel* summary_;
  std::vector<FrontStep> steps_;
};

}  // namespace tmsarch::ui
