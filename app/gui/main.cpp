#include <QApplication>
#include <QStringList>

#include "main/MainWindow.h"

// The desktop application: `tmsarch [PROJECT]` opens the project, or the
// embedded default project (the paper setup) when none is given.
int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("tmsarch"));
  QApplication::setOrganizationName(QStringLiteral("tmsarch"));
  QApplication::setApplicationVersion(QStringLiteral(TMSARCH_VERSION));
  tmsarch::ui::MainWindow window;
  const QStringList args = QApplication::arguments();
  if (args.size() > 1) window.openProject(args.at(1));
  window.show();
  return QApplication::exec();
}
