#pragma once

#include <QUndoCommand>

#include "core/model/Project.h"

namespace tmsarch::ui {

class ProjectDocument;

// One edit of the project as a pair of snapshots. Projects are a few kB, so
// whole snapshots are cheaper than per-field inverse operations and cannot
// drift out of step with the data model.
class ProjectEditCommand : public QUndoCommand {
 public:
  ProjectEditCommand(ProjectDocument* document, Project before, Project after, const QString& text);
  void undo() override;
  void redo() override;

 private:
  ProjectDocument* document_;
  Project before_;
  Project after_;
};

}  // namespace tmsarch::ui
