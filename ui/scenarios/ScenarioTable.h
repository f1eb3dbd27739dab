#pragma once

#include <QTableWidget>
#include <vector>

#include "core/model/Scenario.h"

namespace tmsarch::ui {

class ProjectDocument;

// The scenarios of one kind (fixed-mode tests or dynamic tests, docs/method.md#test-cases) as
// an editable table; each cell edit is one undoable project edit.
class ScenarioTable : public QTableWidget {
  Q_OBJECT
 public:
  ScenarioTable(ProjectDocument* document, Scenario::Kind kind, QWidget* parent = nullptr);

  // Index into Project::scenarios of the current row, -1 when none.
  int currentScenario() const;
  int rowOfScenario(int scenario) const;
  const std::vector<int>& scenarios() const { return scenarios_; }
  Scenario::Kind kind() const { return kind_; }
  // Background of a cell whose value is a problem (it also gets a warning
  // icon and the problem in its tooltip).
  static QColor invalidCellColour() { return {0xfd, 0xe0, 0xe0}; }

 signals:
  void currentScenarioChanged(int scenario);
  // A typed value was not taken; `reason` says why and what was kept.
  void inputRefused(const QString& reason);

 private:
  void refresh();
  void cellEdited(int row, int column);

  ProjectDocument* document_;
  Scenario::Kind kind_;
  std::vector<int> scenarios_;  // row -> index into Project::scenarios
  bool refreshing_ = false;
};

}  // namespace tmsarch::ui
