#pragma once

#include <QString>
#include <QTemporaryDir>

#include "core/model/Project.h"

class QGraphicsView;
class QPointF;
class QTableWidget;
class QWidget;
class QPoint;

namespace tmsarch::ui::test {

// Drags with the left button from one scene point to another on the view's
// viewport: press, intermediate moves, release (real mouse events).
void dragInView(QGraphicsView* view, const QPointF& fromScene, const QPointF& toScene);

// The same on any widget, between widget points.
void dragInWidget(QWidget* widget, const QPoint& from, const QPoint& to);

// A double click opens the cell's editor with its text selected; typing
// replaces it and Return commits (real mouse and key events).
void typeIntoCell(QTableWidget* table, int row, int column, const QString& text);

// The default project cut down for fast GUI tests: `sequences` sampled
// sequences and two short scenarios (one fixed, one dynamic), one worker
// thread so the GUI thread keeps a core of its own.
Project tinyStudyProject(int sequences, double duration_s = 60);

// Settings stay inside the test: recent files are written to a scratch
// organisation.
void isolateSettings();

}  // namespace tmsarch::ui::test
