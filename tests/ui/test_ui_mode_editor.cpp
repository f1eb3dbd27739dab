// The mode editor driven like a user: keyboard shortcuts add a mode, mouse
// drags on the canvas draw its heat transfers, Ctrl+Z / Ctrl+Shift+Z undo
// and redo, a click and Delete remove one, and the mode survives saving
// and reopening. Also the conditions form, the component library and the
// unsaved-changes prompt.
#include <QAbstractButton>
#include <QCheckBox>
#include <QComboBox>
#include <QGraphicsView>
#include <QLineEdit>
#include <QListWidget>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "core/model/ProjectFile.h"
#include "tests/ui/UiTestSupport.h"
#include "ui/components/ComponentLibraryEditor.h"
#include "ui/document/ProjectDocument.h"
#include "ui/main/MainWindow.h"
#include "ui/main/RecentFiles.h"
#include "ui/modes/ConstraintGraphScene.h"
#include "ui/modes/ModeConditionsForm.h"
#include "ui/modes/ModeEditor.h"
#include "ui/widgets/DiagnosticList.h"
#include "ui/widgets/ZoomableGraphicsView.h"

using namespace tmsarch;
using namespace tmsarch::ui;

namespace {

int idx(const Project& p, const char* id) {
  return p.componentIndex(id);
}

}  // namespace

class ModeEditorTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void drawModeByDraggingUndoRedoSaveAndReopen() {
    MainWindow w;
    w.setQuietErrors(true);
    w.show();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    w.tabs()->setCurrentIndex(MainWindow::ModesTab);
    ModeEditor* editor = w.modeEditor();
    const Project& p = w.document()->project();
    const std::size_t modesBefore = p.modes.size();
    const int added = static_cast<int>(modesBefore);  // a new mode goes last

    // Ctrl+Shift+M adds an empty mode at the end of the list.
    QTest::keyClick(&w, Qt::Key_M, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(p.modes.size(), modesBefore + 1);
    QCOMPARE(editor->currentMode(), added);
    QCOMPARE(p.modes[added].number, 14);
    QVERIFY(p.modes[added].edges.empty());
    QVERIFY(!editor->problems()->isHidden());  // an empty mode is reported next to the canvas

    ConstraintGraphScene* scene = editor->scene();
    ZoomableGraphicsView* view = editor->view();
    const int lcc = idx(p, "LCC"), cab = idx(p, "CAB"), rad1 = idx(p, "RAD1"), chl = idx(p, "CHL");
    test::dragInView(view, scene->nodePosition(lcc), scene->nodePosition(cab));
    QCOMPARE(p.modes[added].edges, (std::vector<HeatTransfer>{{lcc, cab}}));
    test::dragInView(view, scene->nodePosition(rad1), scene->nodePosition(chl));
    const std::vector<HeatTransfer> both{{lcc, cab}, {rad1, chl}};
    QCOMPARE(p.modes[added].edges, both);
    QCOMPARE(scene->heatTransferCount(), 2);

    // A drag that ends on its start node or repeats an edge adds nothing.
    const int steps = w.document()->undoStack()->count();
    test::dragInView(view, scene->nodePosition(lcc), scene->nodePosition(lcc) + QPointF(5, 5));
    test::dragInView(view, scene->nodePosition(lcc), scene->nodePosition(cab));
    QCOMPARE(w.document()->undoStack()->count(), steps);
    QCOMPARE(p.modes[added].edges, both);

    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(p.modes[added].edges, (std::vector<HeatTransfer>{{lcc, cab}}));
    QCOMPARE(scene->heatTransferCount(), 1);
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(p.modes[added].edges, both);
    QCOMPARE(scene->heatTransferCount(), 2);

    // Click the middle of LCC -> CAB to select it, then Delete.
    const QPointF middle = (scene->nodePosition(lcc) + scene->nodePosition(cab)) / 2;
    QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::NoModifier, view->mapFromScene(middle));
    QCOMPARE(scene->selectedHeatTransfers(), (std::vector<int>{0}));
    QTest::keyClick(view->viewport(), Qt::Key_Delete);
    QCOMPARE(p.modes[added].edges, (std::vector<HeatTransfer>{{rad1, chl}}));
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(p.modes[added].edges, both);
    // Two groups {LCC,CAB} and {RAD1,CHL}, each with a pump: the graph is
    // fine. Only the conditions (still the defaults) overlap mode 1's.
    const auto problems = w.document()->diagnosticsUnder("/modes/13");
    QVERIFY(!problems.empty());
    for (const auto& d : problems) QCOMPARE(QString::fromStdString(d.where), QString("/modes/13/conditions"));
    QCOMPARE(editor->problems()->count(), static_cast<int>(problems.size()));
    // Summer with a heated cabin is a situation no other mode covers: step
    // the season selector down from winter with the keyboard.
    QComboBox* season = editor->conditionsForm()->findChild<QComboBox*>("season");
    QVERIFY(season);
    season->setFocus();
    QTest::keyClick(season, Qt::Key_Down);
    QCOMPARE(p.modes[added].conditions.season, Season::Summer);
    QVERIFY2(w.document()->diagnosticsUnder("/modes/13").empty(),
             formatDiagnostics(w.document()->diagnosticsUnder("/modes/13")).c_str());
    QVERIFY(editor->problems()->isHidden());

    QTemporaryDir dir;
    const QString path = dir.filePath("drawn.json");
    QVERIFY(w.isWindowModified());
    QVERIFY(w.saveProjectTo(path));
    QVERIFY(!w.isWindowModified());
    QCOMPARE(w.recentFiles()->files().front(), path);

    MainWindow reopened;
    reopened.setQuietErrors(true);
    QVERIFY(reopened.openProject(path));
    const Project& q = reopened.document()->project();
    QCOMPARE(q.modes.size(), modesBefore + 1);
    QCOMPARE(q.modes[added].number, 14);
    QCOMPARE(q.modes[added].edges, both);
    reopened.modeEditor()->setCurrentMode(added);
    QCOMPARE(reopened.modeEditor()->scene()->heatTransferCount(), 2);
  }

  void conditionsFormEditIsOneUndoableStep() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    ModeConditionsForm* form = w.modeEditor()->conditionsForm();
    const std::string before = w.document()->project().modes[0].name;
    QLineEdit* name = form->nameEdit();
    name->setFocus();
    name->selectAll();
    QTest::keyClicks(name, "heat everything");
    QTest::keyClick(name, Qt::Key_Return);
    QCOMPARE(w.document()->project().modes[0].name, std::string("heat everything"));
    QCOMPARE(w.modeEditor()->modeList()->item(0)->text(), QString("Mode 1 — heat everything"));
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->project().modes[0].name, before);
  }

  void duplicateAndRemoveMode() {
    MainWindow w;
    ModeEditor* editor = w.modeEditor();
    const Project& p = w.document()->project();
    editor->setCurrentMode(2);
    editor->duplicateModeAction()->trigger();
    QCOMPARE(p.modes.size(), std::size_t{14});
    // The copy goes last, where its number (the next free one) puts it.
    QCOMPARE(p.modes[13].edges, p.modes[2].edges);
    QCOMPARE(p.modes[13].number, 14);
    QCOMPARE(p.modes[13].name, p.modes[2].name + " (copy)");
    QCOMPARE(editor->currentMode(), 13);
    editor->removeModeAction()->trigger();
    QCOMPARE(p.modes.size(), std::size_t{13});
    QVERIFY(p == defaultProject());
  }

  void componentLibraryAddsAComponentWithAPump() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    w.tabs()->setCurrentIndex(MainWindow::ComponentsTab);
    ComponentLibraryEditor* lib = w.componentEditor();
    lib->addComponentAction()->trigger();
    const Project& p = w.document()->project();
    QCOMPARE(p.components.size(), std::size_t{8});
    QCOMPARE(lib->currentComponent(), 7);
    QLineEdit* id = lib->idEdit();
    id->setFocus();
    id->selectAll();
    QTest::keyClicks(id, "INV");
    QTest::keyClick(id, Qt::Key_Return);
    QCOMPARE(p.components[7].id, std::string("INV"));
    QVERIFY(lib->pumpCheck()->isEnabled());
    // On the box itself: a wide check box only reacts on its box and text.
    QTest::mouseClick(lib->pumpCheck(), Qt::LeftButton, Qt::NoModifier, QPoint(8, lib->pumpCheck()->height() / 2));
    QVERIFY(p.components[7].pump.has_value());
    QCOMPARE(p.pumpPriority.back(), std::string("INV"));
    // The new component is a node of the mode canvas.
    w.modeEditor()->setCurrentMode(0);
    test::dragInView(w.modeEditor()->view(), w.modeEditor()->scene()->nodePosition(7),
                     w.modeEditor()->scene()->nodePosition(idx(p, "RAD2")));
    QCOMPARE(p.modes[0].edges.back(), (HeatTransfer{7, idx(p, "RAD2")}));
  }

  void unsavedChangesPromptGuardsNewProject() {
    MainWindow w;
    w.setQuietErrors(true);
    w.document()->edit("name", [](Project& p) { p.name = "changed"; });
    int asked = 0;
    w.setUnsavedChangesPrompt([&] {
      ++asked;
      return QMessageBox::Cancel;
    });
    QVERIFY(!w.maybeSave());
    QCOMPARE(asked, 1);
    QCOMPARE(w.document()->project().name, std::string("changed"));
    w.setUnsavedChangesPrompt([] { return QMessageBox::Discard; });
    QVERIFY(w.maybeSave());
    QTemporaryDir dir;
    QVERIFY(w.saveProjectTo(dir.filePath("a.json")));
    w.setUnsavedChangesPrompt([&] {
      ++asked;
      return QMessageBox::Cancel;
    });
    QVERIFY(w.maybeSave());  // nothing unsaved: no question
    QCOMPARE(asked, 1);
  }

  // The real question box: Alt+D on the keyboard discards the edits and the
  // New command goes on with the default project.
  void altDDiscardsTheUnsavedChanges() {
    MainWindow w;
    w.setQuietErrors(true);
    w.show();
    w.document()->edit("name", [](Project& p) { p.name = "changed"; });
    QAction* newAction = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
      if (a->text() == QLatin1String("&New")) newAction = a;
    QVERIFY(newAction);
    QStringList buttons;
    bool pressed = false;
    QTimer poll;
    poll.setInterval(20);
    QObject::connect(&poll, &QTimer::timeout, [&] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box || !box->isVisible()) return;
      poll.stop();
      for (QAbstractButton* b : box->buttons()) buttons << b->text();
      box->activateWindow();
      if (QTest::qWaitForWindowActive(box)) QTest::keyClick(box, Qt::Key_D, Qt::AltModifier);
      pressed = true;
      // A shortcut that did nothing leaves the box open: close it as Cancel
      // so that the test fails instead of waiting.
      QTimer::singleShot(2000, box, [box] { box->reject(); });
    });
    poll.start();
    newAction->trigger();
    QVERIFY(pressed);
    buttons.sort();
    QCOMPARE(buttons, QStringList({"&Discard", "&Save", "Cancel"}));
    QVERIFY(!w.document()->isModified());
    QCOMPARE(w.document()->project().name, defaultProject().name);
  }
};

QTEST_MAIN(ModeEditorTest)
#include "test_ui_mode_editor.moc"
