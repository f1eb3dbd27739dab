// Edits that used to be silent or lossy now say what happened: a number
// field refuses text and negative pump heads with a reason, a delete says
// what it took and that Ctrl+Z restores it, drive-cycle errors name the file
// and the line, cycles are stored relative to the project file, Save As adds
// the extension. A new mode goes last; Help has a guide and the version;
// the window fits 1024 x 700; a running study shows its elapsed and
// remaining time.
#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGraphicsScene>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <functional>
#include <memory>

#include "core/model/AtomicFile.h"
#include "core/model/ProjectFile.h"
#include "core/model/ProjectSchema.h"
#include "tests/ui/UiTestSupport.h"
#include "ui/components/ComponentLibraryEditor.h"
#include "ui/document/ProjectDocument.h"
#include "ui/main/GuideDialog.h"
#include "ui/main/MainWindow.h"
#include "ui/modes/ComponentNodeItem.h"
#include "ui/modes/ModeEditor.h"
#include "ui/results/ArchitectureViewPanel.h"
#include "ui/scenarios/ScenarioEditor.h"
#include "ui/scenarios/ScenarioTable.h"
#include "ui/study/ObjectiveEditor.h"
#include "ui/study/StudyProgressPanel.h"
#include "ui/study/StudyRunner.h"
#include "ui/study/StudySettingsForm.h"
#include "ui/widgets/DiagnosticList.h"
#include "ui/widgets/InputNote.h"
#include "ui/widgets/ZoomableGraphicsView.h"

using namespace tmsarch;
using namespace tmsarch::ui;

namespace {

// The tool button showing `action` in one of the window's tool bars.
QWidget* buttonFor(QWidget* root, QAction* action) {
  for (QToolBar* bar : root->findChildren<QToolBar*>())
    if (QWidget* w = bar->widgetForAction(action)) return w;
  return nullptr;
}

// Runs `handle` on the next modal dialog once it is shown: polls, since a
// loaded machine may take a while to open a file dialog.
void onNextModal(const std::function<void(QWidget*)>& handle) {
  auto* poll = new QTimer;
  auto tries = std::make_shared<int>(0);
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, [poll, tries, handle] {
    QWidget* modal = QApplication::activeModalWidget();
    if (modal && modal->isVisible()) {
      poll->stop();
      poll->deleteLater();
      handle(modal);
    } else if (++*tries > 1500) {  // 30 s: give up, the test fails on what it checks next
      poll->stop();
      poll->deleteLater();
    }
  });
  poll->start();
}

}  // namespace

class EditingTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void textInANumberCellIsRefusedWithAReason() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.tabs()->setCurrentIndex(MainWindow::ScenariosTab);
    ScenarioTable* table = w.scenarioEditor()->fixedTable();
    test::typeIntoCell(table, 0, 4, "cold");
    QCOMPARE(w.document()->project().scenarios[0].ambient_C, 0.0);
    InputNote* note = w.scenarioEditor()->note();
    QVERIFY(note->isVisible());
    QCOMPARE(note->kind(), InputNote::Kind::Refused);
    QVERIFY2(note->text().contains("“cold” is not a number; Ambient [°C] of fixed-mode-1 keeps 0."),
             qPrintable(note->text()));
    QTRY_COMPARE(table->item(0, 4)->text(), QString("0"));
    QCOMPARE(w.document()->undoStack()->count(), 0);
  }

  void robustFrontSpreadsAreEditedInPercentAndUndone() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.tabs()->setCurrentIndex(MainWindow::StudyTab);
    const std::vector<QDoubleSpinBox*>& edits = w.studySettings()->spreadEdits();
    QCOMPARE(edits.size(), std::size(schema::kSpreadFields));
    // The defaults shown in percent: UA 10 %, mass 5 %.
    QCOMPARE(edits[0]->value(), 10.0);
    QCOMPARE(edits[1]->value(), 5.0);
    QDoubleSpinBox* ua = edits[0];
    ua->setFocus();
    ua->selectAll();
    QTest::keyClicks(ua, "25");
    QTest::keyClick(ua, Qt::Key_Return);
    QCOMPARE(w.document()->project().uncertainty.spreads.ua, 0.25);
    QCOMPARE(w.document()->project().uncertainty.spreads.mass, 0.05);
    QCOMPARE(w.document()->undoStack()->count(), 1);
    QCOMPARE(w.document()->undoStack()->undoText(), QString("Change UA spread"));
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->project().uncertainty.spreads.ua, 0.10);
    QCOMPARE(ua->value(), 10.0);
    // A spread of 100 % or more would let a value reach zero: not offered.
    QCOMPARE(ua->maximum(), 99.9);
    w.document()->undoStack()->setClean();
  }

  // A project file written before objectives were saved opens with the
  // paper's Eq. 9 and says so beside the objective; choosing a preset is one
  // undoable edit (docs/method.md#objective).
  void anOldProjectOpensWithEq9AndSaysSoAndThePresetIsUndoable() {
    QTemporaryDir dir;
    const QString path = dir.filePath("old.json");
    Project old = defaultProject();
    old.objective.reset();
    saveProject(old, path.toStdString());
    QVERIFY(!QString::fromStdString(serializeProject(old)).contains("\"objective\""));
    MainWindow w;
    w.setQuietErrors(true);
    QVERIFY(w.openProject(path));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.tabs()->setCurrentIndex(MainWindow::StudyTab);
    ObjectiveEditor* editor = w.studySettings()->objectiveEditor();
    QCOMPARE(editor->presetChoice()->currentData().toString(), QString("paper-eq9"));
    QVERIFY(editor->note()->isVisible());
    QVERIFY2(editor->note()->text().contains("states no objective"), qPrintable(editor->note()->text()));
    QVERIFY(editor->formula()->text().contains("energy_kWh/max + t_heat_s/max"));
    // Choose "equal service" with the keyboard on the focused list.
    QComboBox* choice = editor->presetChoice();
    choice->setFocus();
    QTest::keyClick(choice, Qt::Key_Down);
    QCOMPARE(w.document()->project().objective, std::optional<ObjectiveSpec>(equalServiceObjective()));
    QVERIFY(!editor->note()->isVisible());
    QVERIFY(editor->formula()->text().contains("battery_deficit_Kh/max"));
    QCOMPARE(w.document()->undoStack()->undoText(), QString("Change objective"));
    w.document()->undoStack()->undo();
    QVERIFY(!w.document()->project().objective);
    QCOMPARE(choice->currentData().toString(), QString("paper-eq9"));
    QVERIFY(editor->note()->isVisible());
    w.document()->undoStack()->setClean();
  }

  void aNegativePumpHeadIsRefusedNotMadePositive() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.tabs()->setCurrentIndex(MainWindow::ComponentsTab);
    ComponentLibraryEditor* editor = w.componentEditor();
    const int lcc = w.document()->project().componentIndex("LCC");
    editor->setCurrentComponent(lcc);
    const double head = w.document()->project().components[lcc].pump->head_kPa;
    QDoubleSpinBox* spin = editor->pumpHead();
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, "-10");
    QTest::keyClick(spin, Qt::Key_Return);
    QCOMPARE(w.document()->project().components[lcc].pump->head_kPa, head);
    QCOMPARE(editor->note()->kind(), InputNote::Kind::Refused);
    QVERIFY2(
        editor->note()->text().contains(QString("The pump head must be above 0; -10 was typed, %1 is kept.").arg(head)),
        qPrintable(editor->note()->text()));
    QCOMPARE(spin->value(), head);

    // A positive head is taken and clears the note.
    spin->selectAll();
    QTest::keyClicks(spin, "55");
    QTest::keyClick(spin, Qt::Key_Return);
    QCOMPARE(w.document()->project().components[lcc].pump->head_kPa, 55.0);
    QCOMPARE(editor->note()->kind(), InputNote::Kind::None);
  }

  void deletingAComponentSaysWhatWentAndUndoRestoresIt() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.tabs()->setCurrentIndex(MainWindow::ComponentsTab);
    ComponentLibraryEditor* editor = w.componentEditor();
    const Project before = w.document()->project();
    const int bat = before.componentIndex("BAT");
    int transfers = 0;
    QStringList modes;
    for (const Mode& m : before.modes) {
      int here = 0;
      for (const HeatTransfer& e : m.edges) here += e.from == bat || e.to == bat;
      transfers += here;
      if (here) modes << QString::number(m.number);
    }
    QVERIFY(transfers > 0);
    editor->setCurrentComponent(bat);
    QWidget* remove = buttonFor(editor, editor->removeComponentAction());
    QVERIFY(remove);
    QTest::mouseClick(remove, Qt::LeftButton);
    QCOMPARE(w.document()->project().componentIndex("BAT"), -1);
    QCOMPARE(editor->note()->kind(), InputNote::Kind::Removed);
    QCOMPARE(editor->note()->text(),
             QString("Removed BAT and its %1 heat transfer(s) in mode(s) %2. Ctrl+Z restores them.")
                 .arg(transfers)
                 .arg(modes.join(", ")));
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(w.document()->project() == before);
  }

  void driveCycleErrorsNameTheFileAndLine() {
    QTemporaryDir dir;
    const QString path = dir.filePath("picture.png");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("\x89PNG\r\nIHDR\n");
    f.close();
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.tabs()->setCurrentIndex(MainWindow::ScenariosTab);
    w.scenarioEditor()->selectScenario(0);
    QVERIFY(!w.scenarioEditor()->importCycle(path, false));
    DiagnosticList* problems = w.scenarioEditor()->cycleProblems();
    QVERIFY(problems->isVisible());
    QVERIFY2(
        problems->item(0)->text().startsWith("picture.png, line 1: not a drive cycle: neither a `time_s,speed_mph` "
                                             "CSV nor an EPA schedule"),
        qPrintable(problems->item(0)->text()));
  }

  void cyclesAreStoredRelativeToTheProjectFile() {
    QTemporaryDir dir;
    QDir(dir.path()).mkpath("cycles");
    const QString cycle = dir.filePath("cycles/city.csv");
    writeFileAtomically(cycle.toStdString(), "time_s,speed_kmh\n0,0\n10,30\n20,0\n");
    MainWindow w;
    w.setQuietErrors(true);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.scenarioEditor()->selectScenario(0);
    QVERIFY(w.scenarioEditor()->importCycle(cycle, false));  // untitled: absolute for now
    QCOMPARE(QString::fromStdString(w.document()->project().scenarios[0].cycle), cycle);

    // Save As with a name typed without an extension (what the dialog returns).
    QVERIFY(w.saveProjectTo(dir.filePath("car")));
    QCOMPARE(w.document()->filePath(), dir.filePath("car.json"));
    QVERIFY(QFile::exists(dir.filePath("car.json")));
    const Project saved = loadProject(dir.filePath("car.json").toStdString());
    QCOMPARE(saved.scenarios[0].cycle, std::string("cycles/city.csv"));
    QCOMPARE(w.document()->project().scenarios[0].cycle, std::string("cycles/city.csv"));
    QVERIFY(!w.document()->isModified());

    // Saved elsewhere, outside the cycle's folder: absolute again.
    QTemporaryDir other;
    QVERIFY(w.saveProjectTo(other.filePath("moved")));
    QCOMPARE(QString::fromStdString(loadProject(other.filePath("moved.json").toStdString()).scenarios[0].cycle), cycle);
  }

  void aNewModeGoesLast() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.tabs()->setCurrentIndex(MainWindow::ModesTab);
    ModeEditor* modes = w.modeEditor();
    const int count = static_cast<int>(w.document()->project().modes.size());
    modes->setCurrentMode(0);
    QWidget* add = buttonFor(modes, modes->addModeAction());
    QVERIFY(add);
    QTest::mouseClick(add, Qt::LeftButton);
    const auto& list = w.document()->project().modes;
    QCOMPARE(static_cast<int>(list.size()), count + 1);
    QCOMPARE(list.back().name, std::string("new mode"));
    QCOMPARE(modes->currentMode(), count);
  }

  void modeNamesAreShownWholeAt1024x700() {
    MainWindow w;
    w.resize(1024, 700);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCOMPARE(w.size(), QSize(1024, 700));
    w.tabs()->setCurrentIndex(MainWindow::ModesTab);
    auto* list = w.modeEditor()->findChild<QListWidget*>();
    QVERIFY(list);
    QCoreApplication::processEvents();
    const Project& p = w.document()->project();
    for (int m = 0; m < list->count(); ++m) {
      QListWidgetItem* item = list->item(m);
      const QString title = item->text();
      QVERIFY(title.endsWith(QString::fromStdString(p.modes[m].name)));
      QCOMPARE(item->toolTip().section('\n', 0, 0), title);
      // The wrapped text fits in the row drawn for it.
      const QRect row = list->visualItemRect(item);
      const QRect needed =
          list->fontMetrics().boundingRect(QRect(0, 0, row.width() - 8, 10000), Qt::TextWordWrap, title);
      QVERIFY2(needed.height() <= row.height() && row.right() <= list->viewport()->width(),
               qPrintable(QString("%1: needs %2 px, has %3").arg(title).arg(needed.height()).arg(row.height())));
    }
  }

  void modeCanvasShowsEveryComponentAt1024x700() {
    MainWindow w;
    w.resize(1024, 700);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.tabs()->setCurrentIndex(MainWindow::ModesTab);
    QCoreApplication::processEvents();
    auto* canvas = w.modeEditor()->findChild<ZoomableGraphicsView*>();
    QVERIFY(canvas);
    const QRect visible = canvas->viewport()->rect();
    int nodes = 0;
    for (QGraphicsItem* item : canvas->scene()->items()) {
      if (!dynamic_cast<ComponentNodeItem*>(item)) continue;
      ++nodes;
      const QRect at = canvas->mapFromScene(item->sceneBoundingRect()).boundingRect();
      QVERIFY2(visible.contains(at), qPrintable(QString("a component at %1,%2 %3x%4 is cut off (view %5x%6)")
                                                    .arg(at.x())
                                                    .arg(at.y())
                                                    .arg(at.width())
                                                    .arg(at.height())
                                                    .arg(visible.width())
                                                    .arg(visible.height())));
    }
    QCOMPARE(nodes, static_cast<int>(w.document()->project().components.size()));
  }

  void resultsPageDoesNotOverlapAt1024x700() {
    MainWindow w;
    w.resize(1024, 700);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.tabs()->setCurrentIndex(MainWindow::ResultsTab);
    QCoreApplication::processEvents();
    QCOMPARE(w.size(), QSize(1024, 700));
    ArchitectureViewPanel* view = w.architectureView();
    QLabel* summary = view->summary();
    summary->setText("<b>arch-001</b>: 9 valves, 4 T-junctions, 1 crosses — complexity factor 14 (multi-way 11)");
    QCoreApplication::processEvents();
    QWidget* canvas = view->view();
    const QRect summaryRect(summary->mapTo(view, QPoint()), summary->size());
    const QRect canvasRect(canvas->mapTo(view, QPoint()), canvas->size());
    QVERIFY2(!summaryRect.intersects(canvasRect), "the summary line overlaps the drawing");
    QVERIFY(summary->height() >= summary->heightForWidth(summary->width()));
  }

  void helpHasAGuideAndTheVersion() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QString guide;
    onNextModal([&](QWidget* modal) {
      if (auto* browser = modal->findChild<QTextBrowser*>()) guide = browser->toPlainText();
      QTest::keyClick(modal, Qt::Key_Escape);
    });
    QTest::keyClick(&w, Qt::Key_F1);
    for (const char* word : {"Modes", "Components", "Scenarios", "Study", "Results", "LCC", "CHL", "DT", "RAD",
                             "liquid-cooled condenser", "chiller", "radiator", "Mode", "Group", "Driving pump",
                             "Tune the front and the next ranks", "tuned objective", "entered or left the front"})
      QVERIFY2(guide.contains(QLatin1String(word)), word);
    QVERIFY(versionText().startsWith("tmsarch "));
    QVERIFY(versionText().contains(QRegularExpression("\\d+\\.\\d+\\.\\d+")));
  }

  void aRunningStudyShowsElapsedAndRemainingTime() {
    MainWindow w;
    w.setQuietErrors(true);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.document()->edit("small", [](Project& p) { p = test::tinyStudyProject(12, 600); });
    w.tabs()->setCurrentIndex(MainWindow::StudyTab);
    QSignalSpy finished(w.runner(), &StudyRunner::finished);
    QTest::keyClick(&w, Qt::Key_F5);
    QVERIFY(w.runner()->isRunning());
    const QRegularExpression running("^Elapsed \\d+:\\d\\d — about \\d+:\\d\\d left$");
    QTRY_VERIFY_WITH_TIMEOUT(running.match(w.progressPanel()->timeText()).hasMatch() || !finished.isEmpty(), 60000);
    QVERIFY2(finished.isEmpty(), "the study ended before an estimate was shown");
    QTest::keyClick(&w, Qt::Key_Escape);  // cancels
    QVERIFY(finished.wait(10000));
    QVERIFY2(w.progressPanel()->timeText().contains(QRegularExpression("^Took \\d+:\\d\\d$")),
             qPrintable(w.progressPanel()->timeText()));
    QCOMPARE(StudyProgressPanel::formatDuration(3723), QString("1:02:03"));
    QCOMPARE(StudyProgressPanel::formatDuration(7), QString("0:07"));
  }
};

QTEST_MAIN(EditingTest)
#include "test_ui_editing.moc"
