#include "UiTestSupport.h"

#include <QCoreApplication>
#include <QGraphicsView>
#include <QSettings>
#include <QTest>

#include "model/ProjectFile.h"

namespace tmsarch::ui::test {

void dragInView(QGraphicsView* view, const QPointF& fromScene, const QPointF& toScene) {
  QWidget* viewport = view->viewport();
  const QPoint from = view->mapFromScene(fromScene);
  const QPoint to = view->mapFromScene(toScene);
  QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, from);
  constexpr int kSteps = 5;
  // Moves go through the window: the widget overload of mouseMove only
  // moves the cursor, which the offscreen platform does not turn into events.
  QWidget* top = viewport->window();
  for (int i = 1; i <= kSteps; ++i)
    QTest::mouseMove(top->windowHandle(), viewport->mapTo(top, from + (to - from) * i / kSteps));
  QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, to);
}

Project tinyStudyProject(int sequences, double duration_s) {
  Project p = defaultProject();
  p.study.sequences = sequences;
  p.study.threads = 1;
  std::vector<Scenario> kept;
  for (const Scenario& s : p.scenarios)
    if (s.name == "fixed-mode-1" || s.kind == Scenario::Kind::Dynamic) {
      Scenario copy = s;
      copy.duration_s = duration_s;
      if (kept.size() < 2) kept.push_back(copy);
    }
  p.scenarios = kept;
  return p;
}

void isolateSettings() {
  QCoreApplication::setOrganizationName(QStringLiteral("tmsarch-tests"));
  QCoreApplication::setApplicationName(QStringLiteral("tmsarch-ui-tests"));
  QSettings().clear();
}

}  // namespace tmsarch::ui::test
