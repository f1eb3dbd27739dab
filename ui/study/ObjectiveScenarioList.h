#pragma once

#include <QWidget>

class QLabel;
class QListWidget;

namespace tmsarch::ui {

class ProjectDocument;

// The scenarios the objective reads (docs/method.md#objective), one
// checkable row per scenario of the project; ticking or clearing one is one
// undoable edit. None ticked is the default — the dynamic scenarios, all of
// them when there is none — and the line under the list says which those are.
class ObjectiveScenarioList : public QWidget {
  Q_OBJECT
 public:
  explicit ObjectiveScenarioList(ProjectDocument* document, QWidget* parent = nullptr);

  QListWidget* list() const { return list_; }
  QLabel* hint() const { return hint_; }

 private:
  void refresh();
  void itemToggled();

  ProjectDocument* document_;
  QListWidget* list_;
  QLabel* hint_;
  bool refreshing_ = false;
};

}  // namespace tmsarch::ui
