#pragma once

#include <QWidget>
#include <vector>

class QListWidget;
class QAction;
class QLabel;

namespace tmsarch::ui {

class ConstraintGraphScene;
class DiagnosticList;
class ModeConditionsForm;
class ProjectDocument;
class ZoomableGraphicsView;

// Edits the operating modes (docs/method.md#modes-and-groups): the list of modes, the selected
// mode's constraint graph on a canvas and its conditions in a form, with the
// validation messages of that mode underneath.
class ModeEditor : public QWidget {
  Q_OBJECT
 public:
  explicit ModeEditor(ProjectDocument* document, QWidget* parent = nullptr);

  int currentMode() const { return current_; }  // index into Project::modes, -1 when none
  void setCurrentMode(int index);
  ConstraintGraphScene* scene() const { return scene_; }
  ZoomableGraphicsView* view() const { return view_; }
  QListWidget* modeList() const { return list_; }
  ModeConditionsForm* conditionsForm() const { return form_; }
  DiagnosticList* problems() const { return problems_; }
  QAction* addModeAction() const { return add_; }
  QAction* duplicateModeAction() const { return duplicate_; }
  QAction* removeModeAction() const { return remove_; }

 signals:
  void statusMessage(const QString& message);

 private:
  void refresh();
  void refreshDetail();
  void addHeatTransfer(int from, int to);
  void removeHeatTransfers(const std::vector<int>& edges);
  void addMode(bool duplicateCurrent);
  void removeMode();

  ProjectDocument* document_;
  int current_ = -1;
  QListWidget* list_;
  ConstraintGraphScene* scene_;
  ZoomableGraphicsView* view_;
  ModeConditionsForm* form_;
  DiagnosticList* problems_;
  QLabel* groups_;
  QAction* add_;
  QAction* duplicate_;
  QAction* remove_;
  QAction* deleteTransfer_;
};

}  // namespace tmsarch::ui
