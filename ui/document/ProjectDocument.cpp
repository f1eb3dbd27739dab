#include "document/ProjectDocument.h"

#include "document/ProjectEditCommand.h"
#include "model/ProjectFile.h"

namespace tmsarch::ui {

ProjectDocument::ProjectDocument(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
  reset(defaultProject(), {});
}

void ProjectDocument::newProject() {
  reset(defaultProject(), {});
}

void ProjectDocument::load(const QString& path) {
  // Lenient: a project saved with problems opens again, and revalidate()
  // shows them; only a file whose structure is broken throws, before
  // anything changes.
  LoadedProject loaded = loadProjectForEditing(path.toStdString());
  reset(loaded.project, path);
}

void ProjectDocument::save(const QString& path) {
  saveProject(project_, path.toStdString());
  undo_.setClean();
  if (path != path_) {
    path_ = path;
    emit filePathChanged(path_);
  }
  revalidate();
}

void ProjectDocument::edit(const QString& description, const std::function<void(Project&)>& change) {
  Project after = project_;
  change(after);
  if (after == project_) return;
  undo_.push(new ProjectEditCommand(this, project_, std::move(after), description));
}

void ProjectDocument::replaceProject(const Project& project) {
  project_ = project;
  revalidate();
  emit projectChanged();
}

std::vector<Diagnostic> ProjectDocument::diagnosticsUnder(const std::string& pointerPrefix) const {
  std::vector<Diagnostic> out;
  for (const auto& d : diagnostics_) {
    const bool under = d.where.compare(0, pointerPrefix.size(), pointerPrefix) == 0 &&
                       (d.where.size() == pointerPrefix.size() || d.where[pointerPrefix.size()] == '/');
    if (under) out.push_back(d);
  }
  return out;
}

void ProjectDocument::revalidate() {
  const std::string file = path_.isEmpty() ? std::string("<unsaved project>") : path_.toStdString();
  diagnostics_.clear();
  try {
    parseProject(serializeProject(project_), file);
  } catch (const InputError& e) {
    diagnostics_ = e.diagnostics();
  }
}

void ProjectDocument::reset(const Project& project, const QString& path) {
  undo_.clear();
  project_ = project;
  path_ = path;
  revalidate();
  emit filePathChanged(path_);
  emit projectChanged();
  emit modifiedChanged(false);
}

}  // namespace tmsarch::ui
