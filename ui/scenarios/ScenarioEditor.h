#pragma once

#include <QWidget>

class QAction;
class QLabel;

namespace tmsarch::ui {

class DiagnosticList;
class DriveCyclePreview;
class InputNote;
class ProjectDocument;
class ScenarioTable;

// Test scenarios (docs/method.md#test-cases): the fixed-mode tests and the dynamic tests
// as tables, and the drive cycle of the selected scenario with an import
// (CSV or EPA text) and a preview plot.
class ScenarioEditor : public QWidget {
  Q_OBJECT
 public:
  explicit ScenarioEditor(ProjectDocument* document, QWidget* parent = nullptr);

  ScenarioTable* fixedTable() const { return fixed_; }
  ScenarioTable* dynamicTable() const { return dynamic_; }
  DriveCyclePreview* preview() const { return preview_; }
  DiagnosticList* cycleProblems() const { return cycleProblems_; }
  InputNote* note() const { return note_; }
  void selectScenario(int scenario);

  // Loads `path` as a drive cycle and, when it is valid, makes it the cycle
  // of the selected scenario (or of every scenario). A bad file changes
  // nothing and its located diagnostics are shown under the preview.
  bool importCycle(const QString& path, bool allScenarios);

 private:
  void addScenario(bool dynamic);
  void removeScenario();
  void showSelectedCycle();

  ProjectDocument* document_;
  ScenarioTable* fixed_;
  ScenarioTable* dynamic_;
  DriveCyclePreview* preview_;
  DiagnosticList* cycleProblems_;
  QLabel* cycleLabel_;
  InputNote* note_;
  int selected_ = -1;
  QAction* addFixed_;
  QAction* addDynamic_;
  QAction* remove_;
  QAction* import_;
  QAction* importAll_;
  QAction* useDefault_;
};

}  // namespace tmsarch::ui
