#pragma once

#include <QObject>
#include <QStringList>

class QMenu;

namespace tmsarch::ui {

// The most recently opened or saved project files, newest first, kept in
// QSettings and shown as a File > Open Recent menu.
class RecentFiles : public QObject {
  Q_OBJECT
 public:
  static constexpr int kMaxFiles = 8;
  explicit RecentFiles(QMenu* menu, QObject* parent = nullptr);

  QStringList files() const { return files_; }
  void add(const QString& path);
  void clear();

 signals:
  void openRequested(const QString& path);

 private:
  void rebuildMenu();
  void store();

  QMenu* menu_;
  QStringList files_;
};

}  // namespace tmsarch::ui
