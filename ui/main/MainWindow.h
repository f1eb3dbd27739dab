#pragma once

#include <QMainWindow>
#include <QMessageBox>
#include <functional>
#include <memory>

class QDockWidget;
class QTabWidget;
class QLabel;

namespace tmsarch {
struct ArchitectureResult;
struct StudyResult;
}  // namespace tmsarch

namespace tmsarch::ui {

class ArchitectureSelection;
class ArchitectureTablePanel;
class ArchitectureViewPanel;
class ChosenFront;
class ComparisonPanel;
class ComponentLibraryEditor;
class DiscoveryPanel;
class ExplanationPanel;
class ExplorePanel;
class FrontStepsPanel;
class MetricBrushes;
class ModeEditor;
class ParetoChart;
class ProblemsPanel;
struct ProblemTarget;
class ProjectDocument;
class RecentFiles;
class RecoveryFile;
class ResultsBanner;
class ResultsWorkspace;
class ScenarioEditor;
class StudyProgressPanel;
class StudyResults;
class StudyRunner;
class StudySettingsForm;
class TimeSeriesPanel;

// The application window (README.md#desktop-application): project files, the mode, component and
// scenario editors, the study run with per-stage progress, and the results
// (table, architecture view, Pareto chart, time series, report export).
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // The file operations behind the menu, without dialogs; false with the
  // reason in the status bar (and a message box unless quiet) on failure.
  bool openProject(const QString& path);
  bool saveProjectTo(const QString& path);
  bool save();  // to the current file, or Save As when there is none
  void newProject();
  // Asks whether to save unsaved changes; false when the user cancels.
  bool maybeSave();
  // The unsaved-changes question (Save, Discard, Cancel) as a modal box.
  QMessageBox::StandardButton askToSaveChanges();
  // Replaces the unsaved-changes question (tests answer it without a dialog).
  void setUnsavedChangesPrompt(std::function<QMessageBox::StandardButton()> prompt) { prompt_ = std::move(prompt); }
  // Error messages as modal boxes (default) or only in the status bar.
  void setQuietErrors(bool quiet) { quiet_ = quiet; }

  // After a crash: offers to restore the unsaved edits a killed run left in
  // its recovery file (ui/document/RecoveryFile), saying from when. True
  // when they were restored.
  bool offerRecovery();
  // Replaces the restore question (tests answer it without a dialog).
  void setRecoveryPrompt(std::function<bool(const QString& question)> prompt) { recoveryPrompt_ = std::move(prompt); }
  RecoveryFile* recoveryFile() const { return recovery_; }

  // Reads a finished study directory (tmsarch-cli study --out DIR) into the
  // results, with the project it ran on (which replaces the open one unless
  // they are equal). False, with the reason shown, when the directory is
  // incomplete, of a newer format or inconsistent; nothing changes then.
  bool openStudyResults(const QString& dir);

  bool runStudy();  // false when the project has problems or a study runs
  void cancelStudy();
  bool exportReport(const QString& path);  // .pdf or .html
  // File → Export Architecture… without its dialog: the current architecture
  // (and the comparison one, when chosen) in the format of the extension,
  // drawn in the mode the architecture view shows.
  bool exportArchitectures(const QString& path);
  // Edit → Copy Drawing as SVG/PNG: the current architecture as the view shows it.
  bool copyDrawing(bool png);
  // Replaces the Export Architecture file dialog (tests name the file).
  void setArchitectureExportFileName(std::function<QString()> chooser) { exportFileName_ = std::move(chooser); }

  ProjectDocument* document() const { return document_; }
  StudyRunner* runner() const { return runner_; }
  StudyResults* results() const { return results_; }
  ArchitectureSelection* selection() const { return selection_; }
  ModeEditor* modeEditor() const { return modes_; }
  ComponentLibraryEditor* componentEditor() const { return components_; }
  ScenarioEditor* scenarioEditor() const { return scenarios_; }
  StudyProgressPanel* progressPanel() const { return progress_; }
  ArchitectureTablePanel* architectureTable() const { return table_; }
  ArchitectureViewPanel* architectureView() const { return view_; }
  ParetoChart* paretoChart() const { return pareto_; }
  // The front over several metrics chosen in the Pareto chart, which the
  // parallel coordinates mark too.
  ChosenFront* chosenFront() const { return chosenFront_; }
  FrontStepsPanel* frontSteps() const { return frontSteps_; }
  ComparisonPanel* comparison() const { return comparison_; }
  // The parallel-coordinates view of every metric and its brushes, which
  // filter the table, the Pareto chart, the comparison and the explanation
  // beside the chart; saved with the project.
  ExplorePanel* explore() const { return explore_; }
  MetricBrushes* brushes() const { return brushes_; }
  ExplanationPanel* explanation() const { return explanation_; }
  StudySettingsForm* studySettings() const { return settings_; }
  // The Results tab's panels, each a dock (ResultsWorkspace.h).
  ResultsWorkspace* workspace() const { return workspace_; }
  DiscoveryPanel* discovery() const { return discovery_; }
  TimeSeriesPanel* timeSeries() const { return series_; }
  RecentFiles* recentFiles() const { return recent_; }
  ResultsBanner* resultsBanner() const { return banner_; }
  QTabWidget* tabs() const { return tabs_; }
  // Every problem of the project in the user's words; shown while there are any.
  ProblemsPanel* problemsPanel() const { return problemsPanel_; }
  QDockWidget* problemsDock() const { return problemsDock_; }
  // Takes the user to the editor, and the row, a problem is about.
  void goToProblem(const ProblemTarget& target);
  QAction* runAction() const { return run_; }
  QAction* undoAction() const { return undo_; }
  QAction* exportAction() const { return export_; }
  QAction* exportArchitectureAction() const { return exportArchitecture_; }
  QAction* copySvgAction() const { return copySvg_; }
  QAction* copyPngAction() const { return copyPng_; }
  QAction* resetLayoutAction() const { return resetLayout_; }

  enum Tab { ModesTab, ComponentsTab, ScenariosTab, StudyTab, ResultsTab };

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();
  void updateTitle();
  void updateProblems();
  void showError(const QString& title, const QString& text);
  void studyArchitectureDone(const std::shared_ptr<const ArchitectureResult>& result);
  void studyFinished(const std::shared_ptr<const StudyResult>& result);
  void updateArchitectureActions();
  void selectFirstParetoArchitecture();
  // Results of a project other than the one now open are closed, never shown.
  void closeResultsOfAnotherProject();
  void saveNodePositions(int row);
  void updateResultsBanner();
  void showBrushes();

  ProjectDocument* document_;
  StudyRunner* runner_;
  StudyResults* results_;
  ArchitectureSelection* selection_;
  QTabWidget* tabs_;
  ModeEditor* modes_;
  ComponentLibraryEditor* components_;
  ScenarioEditor* scenarios_;
  StudySettingsForm* settings_;
  StudyProgressPanel* progress_;
  ArchitectureTablePanel* table_;
  ArchitectureViewPanel* view_;
  // Made before the chart and the parallel coordinates that mark it, so that
  // it learns of a new study before they redraw.
  ChosenFront* chosenFront_;
  ParetoChart* pareto_;
  ComparisonPanel* comparison_;
  MetricBrushes* brushes_;
  ExplorePanel* explore_;
  ExplanationPanel* explanation_;
  FrontStepsPanel* frontSteps_;
  ResultsWorkspace* workspace_;
  DiscoveryPanel* discovery_ = nullptr;
  TimeSeriesPanel* series_;
  ResultsBanner* banner_;
  QString resultsSource_;
  bool discardRun_ = false;  // the running study is of a project closed since
  RecentFiles* recent_ = nullptr;
  QLabel* problemsLabel_;
  ProblemsPanel* problemsPanel_;
  QDockWidget* problemsDock_;
  QAction* run_ = nullptr;
  QAction* cancel_ = nullptr;
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  QAction* export_ = nullptr;
  QAction* exportArchitecture_ = nullptr;
  QAction* copySvg_ = nullptr;
  QAction* copyPng_ = nullptr;
  QAction* openResults_ = nullptr;
  QAction* saveAs_ = nullptr;
  QAction* guide_ = nullptr;
  QAction* resetLayout_ = nullptr;
  std::function<QMessageBox::StandardButton()> prompt_;
  std::function<QString()> exportFileName_;
  std::function<bool(const QString&)> recoveryPrompt_;
  RecoveryFile* recovery_ = nullptr;
  bool quiet_ = false;
};

}  // namespace tmsarch::ui
