#include "ui/document/ProjectEditCommand.h"

#include "ui/document/ProjectDocument.h"

namespace tmsarch::ui {

ProjectEditCommand::ProjectEditCommand(ProjectDocument* document, Project before, Project after, const QString& text)
    : QUndoCommand(text), document_(document), before_(std::move(before)), after_(std::move(after)) {}

void ProjectEditCommand::undo() {
  document_->replaceProject(before_);
}

void ProjectEditCommand::redo() {
  document_->replaceProject(after_);
}

}  // namespace tmsarch::ui
