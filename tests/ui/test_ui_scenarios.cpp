// The scenario editor: the fixed and dynamic tables edit the project cell by
// cell (undoable), a drive cycle imports from CSV into the selected test
// with a preview plot, and a malformed file is reported with its line and
// changes nothing.
#include <qcustomplot.h>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "tests/ui/UiTestSupport.h"
#include "ui/document/ProjectDocument.h"
#include "ui/scenarios/DriveCyclePreview.h"
#include "ui/scenarios/ScenarioEditor.h"
#include "ui/scenarios/ScenarioTable.h"
#include "ui/widgets/DiagnosticList.h"

using namespace tmsarch;
using namespace tmsarch::ui;

class ScenarioEditorTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void tablesSplitFixedAndDynamicTests() {
    ProjectDocument doc;
    ScenarioEditor editor(&doc);
    QCOMPARE(editor.fixedTable()->rowCount(), 12);  // modes 1-6 and 8-13
    QCOMPARE(editor.dynamicTable()->rowCount(), 1);
    QCOMPARE(editor.fixedTable()->item(2, 0)->text(), QString("fixed-mode-3"));
    QCOMPARE(editor.fixedTable()->item(2, 1)->text(), QString("3"));
    QCOMPARE(editor.fixedTable()->item(2, 6)->text(), QString("26"));  // battery0 of mode 3 (Table 2)
  }

  void editingACellIsUndoable() {
    ProjectDocument doc;
    ScenarioEditor editor(&doc);
    ScenarioTable* table = editor.fixedTable();
    table->item(0, 4)->setText("-10");  // ambient of fixed-mode-1
    QCOMPARE(doc.project().scenarios[0].ambient_C, -10.0);
    table->item(0, 4)->setText("cold");  // not a number: ignored
    QCOMPARE(doc.project().scenarios[0].ambient_C, -10.0);
    QTest::qWait(1);
    QCOMPARE(table->item(0, 4)->text(), QString("-10"));
    doc.undoStack()->undo();
    QCOMPARE(doc.project().scenarios[0].ambient_C, 0.0);
    QCOMPARE(table->item(0, 4)->text(), QString("0"));
  }

  void builtInCycleIsPreviewedAsStandIn() {
    ProjectDocument doc;
    ScenarioEditor editor(&doc);
    editor.selectScenario(0);
    QCPGraph* g = editor.preview()->plot()->graph(0);
    QVERIFY(g->dataCount() > 500);  // 596 s at 1 Hz or finer
    QVERIFY(editor.preview()->statsText().contains("stand-in"));
  }

  void importCsvCycleIntoTheSelectedTest() {
    const QString us06 = QStringLiteral(TMSARCH_SHARED_DATA_DIR "/us06.csv");
    if (!QFile::exists(us06)) QSKIP("us06.csv not present in the shared data folder");
    ProjectDocument doc;
    ScenarioEditor editor(&doc);
    editor.selectScenario(3);
    QVERIFY(editor.importCycle(us06, false));
    QCOMPARE(QString::fromStdString(doc.project().scenarios[3].cycle), QFileInfo(us06).absoluteFilePath());
    QCOMPARE(doc.project().scenarios[2].cycle, std::string("default"));
    // US06: 600 samples (0..600 s at 1 Hz), top speed 129.2 km/h.
    QCPGraph* g = editor.preview()->plot()->graph(0);
    QCOMPARE(g->dataCount(), 601);
    bool found = false;
    const QCPRange speeds = g->getValueRange(found);
    QVERIFY(found);
    QVERIFY(std::abs(speeds.upper - 129.2) < 0.5);
    doc.undoStack()->undo();
    QCOMPARE(doc.project().scenarios[3].cycle, std::string("default"));
  }

  void malformedCycleIsReportedAndChangesNothing() {
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.csv");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("time_s,speed_mph\n0,0\n2,10\n1,20\n");  // time goes backwards on line 4
    f.close();
    ProjectDocument doc;
    ScenarioEditor editor(&doc);
    editor.selectScenario(0);
    QVERIFY(!editor.importCycle(path, true));
    QCOMPARE(doc.undoStack()->count(), 0);
    QVERIFY(!editor.cycleProblems()->isHidden());
    QCOMPARE(editor.cycleProblems()->count(), 1);
    QVERIFY(editor.cycleProblems()->item(0)->toolTip().contains("bad.csv"));
    QVERIFY(editor.cycleProblems()->item(0)->toolTip().contains("line 4"));
  }
};

QTEST_MAIN(ScenarioEditorTest)
#include "test_ui_scenarios.moc"
