#pragma once

#include <QString>
#include <QTemporaryDir>

#include "model/Project.h"

class QGraphicsView;
class QPointF;

namespace tmsarch::ui::test {

// Drags with the left button from one scene point to another on the view's
// viewport: press, intermediate moves, release (real mouse events).
void dragInView(QGraphicsView* view, const QPointF& fromScene, const QPointF& toScene);

// The default project cut down for fast GUI tests: `sequences` sampled
// sequences and two short scenarios (one fixed, one dynamic), one worker
// thread so the GUI thread keeps a core of its own.
Project tinyStudyProject(int sequences, double duration_s = 60);

// Settings stay inside the test: recent files are written to a scratch
// organisation.
void isolateSettings();

}  // namespace tmsarch::ui::test
