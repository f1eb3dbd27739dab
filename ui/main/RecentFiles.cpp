#include "ui/main/RecentFiles.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace tmsarch::ui {
namespace {
constexpr auto kKey = "recentProjects";
}

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), menu_(menu) {
  files_ = QSettings().value(kKey).toStringList();
  rebuildMenu();
}

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  files_.removeAll(absolute);
  files_.prepend(absolute);
  while (files_.size() > kMaxFiles) files_.removeLast();
  store();
  rebuildMenu();
}

void RecentFiles::clear() {
  files_.clear();
  store();
  rebuildMenu();
}

void RecentFiles::store() {
  QSettings().setValue(kKey, files_);
}

void RecentFiles::rebuildMenu() {
  menu_->clear();
  for (int i = 0; i < files_.size(); ++i) {
    const QString path = files_[i];
    QAction* a = menu_->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
    a->setToolTip(path);
    a->setStatusTip(path);
    connect(a, &QAction::triggered, this, [this, path] { emit openRequested(path); });
  }
  if (!files_.isEmpty()) menu_->addSeparator();
  QAction* clearAction = menu_->addAction(tr("Clear Recent Files"));
  clearAction->setEnabled(!files_.isEmpty());
  connect(clearAction, &QAction::triggered, this, &RecentFiles::clear);
}

}  // namespace tmsarch::ui
