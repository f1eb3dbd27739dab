// The project document and the library edits behind the editors: undo and
// redo restore exact projects, saving is atomic and loses nothing on
// failure, validation is located, and removing a component renumbers the
// modes that refer to later components.
#include <QFile>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include "core/model/ProjectFile.h"
#include "tests/ui/UiTestSupport.h"
#include "ui/components/ComponentLibraryEdits.h"
#include "ui/document/ProjectDocument.h"
#include "ui/main/MainWindow.h"
#include "ui/modes/ModeEditor.h"
#include "ui/widgets/DiagnosticList.h"

using namespace tmsarch;
using namespace tmsarch::ui;

class DocumentTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void editUndoRedoRestoreExactProjects() {
    ProjectDocument doc;
    const Project original = doc.project();
    QSignalSpy changed(&doc, &ProjectDocument::projectChanged);
    doc.edit("rename", [](Project& p) { p.name = "renamed"; });
    doc.edit("sequences", [](Project& p) { p.study.sequences = 7; });
    QCOMPARE(doc.undoStack()->count(), 2);
    QVERIFY(doc.isModified());
    QCOMPARE(changed.count(), 2);
    doc.undoStack()->undo();
    QCOMPARE(doc.project().study.sequences, original.study.sequences);
    QCOMPARE(doc.project().name, std::string("renamed"));
    doc.undoStack()->undo();
    QVERIFY(doc.project() == original);
    QVERIFY(!doc.isModified());
    doc.undoStack()->redo();
    doc.undoStack()->redo();
    QCOMPARE(doc.project().study.sequences, 7);
    QCOMPARE(doc.undoStack()->undoText(), QString("sequences"));
  }

  void noOpEditRecordsNothing() {
    ProjectDocument doc;
    doc.edit("nothing", [](Project& p) { p.name = p.name; });
    QCOMPARE(doc.undoStack()->count(), 0);
    QVERIFY(!doc.isModified());
  }

  void saveWritesCanonicalFileAndReloads() {
    QTemporaryDir dir;
    const QString path = dir.filePath("p.json");
    ProjectDocument doc;
    doc.edit("seed", [](Project& p) { p.study.seed = 42; });
    QSignalSpy pathChanged(&doc, &ProjectDocument::filePathChanged);
    doc.save(path);
    QVERIFY(!doc.isModified());
    QCOMPARE(doc.filePath(), path);
    QCOMPARE(pathChanged.count(), 1);
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll().toStdString(), serializeProject(doc.project()));
    ProjectDocument other;
    other.load(path);
    QVERIFY(other.project() == doc.project());
    QCOMPARE(other.project().study.seed, std::uint64_t{42});
    QVERIFY(!other.isModified());
    QCOMPARE(other.undoStack()->count(), 0);
  }

  void failedSaveKeepsEditsAndModifiedFlag() {
    ProjectDocument doc;
    doc.edit("seed", [](Project& p) { p.study.seed = 9; });
    bool threw = false;
    try {
      doc.save("/nonexistent-folder-for-tmsarch/p.json");
    } catch (const InputError& e) {
      threw = true;
      QCOMPARE(e.diagnostics().front().file, std::string("/nonexistent-folder-for-tmsarch/p.json"));
    }
    QVERIFY(threw);
    QVERIFY(doc.isModified());
    QCOMPARE(doc.project().study.seed, std::uint64_t{9});
    QVERIFY(doc.filePath().isEmpty());
  }

  void failedLoadLeavesDocumentUnchanged() {
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.json");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{ \"format\": \"tmsarch-project\", ");
    f.close();
    ProjectDocument doc;
    doc.edit("name", [](Project& p) { p.name = "mine"; });
    QVERIFY_THROWS_EXCEPTION(InputError, doc.load(path));
    QCOMPARE(doc.project().name, std::string("mine"));
    QVERIFY(doc.isModified());
  }

  // docs/method.md#faults: a project saved with a validation problem opens again through
  // the function behind File > Open, with the edit intact and the problem
  // shown, so the user can fix it; the strict loader still refuses it.
  void projectSavedWithProblemsReopensWithTheEditAndTheProblems() {
    QTemporaryDir dir;
    const QString path = dir.filePath("overlap.json");
    MainWindow w;
    w.setQuietErrors(true);
    // Mode 2's conditions made equal to mode 1's: the modes contradict.
    w.document()->edit("conditions", [](Project& p) {
      p.modes[1].conditions = p.modes[0].conditions;
      p.modes[1].name = "my edit";
    });
    QVERIFY(!w.document()->diagnosticsUnder("/modes/1/conditions").empty());
    const Project edited = w.document()->project();
    QVERIFY(w.saveProjectTo(path));
    QVERIFY_THROWS_EXCEPTION(InputError, loadProject(path.toStdString()));

    MainWindow reopened;
    reopened.setQuietErrors(true);
    QVERIFY(reopened.openProject(path));
    QVERIFY(reopened.document()->project() == edited);
    QCOMPARE(reopened.document()->project().modes[1].name, std::string("my edit"));
    QCOMPARE(reopened.document()->filePath(), path);
    QVERIFY(!reopened.document()->isModified());
    const auto problems = reopened.document()->diagnosticsUnder("/modes/1/conditions");
    QCOMPARE(problems.size(), std::size_t{1});
    QVERIFY2(problems.front().message.find("modes 1 and 2 contradict each other") != std::string::npos,
             problems.front().format().c_str());
    QCOMPARE(reopened.document()->diagnostics().size(), w.document()->diagnostics().size());
    QVERIFY(reopened.statusBar()->currentMessage().contains("problem"));
    // The mode editor lists the problem under the mode, and it stays there.
    reopened.modeEditor()->setCurrentMode(1);
    QCOMPARE(reopened.modeEditor()->problems()->count(), 1);
    reopened.modeEditor()->setCurrentMode(0);
    reopened.modeEditor()->setCurrentMode(1);
    QCOMPARE(reopened.modeEditor()->problems()->count(), 1);
    // The study refuses to run until the problem is fixed.
    QVERIFY(!reopened.runStudy());

    // A structurally broken file still fails with its location and changes
    // nothing.
    const QString broken = dir.filePath("broken.json");
    QFile f(broken);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{ \"format\": \"tmsarch-project\", ");
    f.close();
    QVERIFY(!reopened.openProject(broken));
    QVERIFY(reopened.statusBar()->currentMessage().contains("line"));
    QVERIFY(reopened.document()->project() == edited);
    QCOMPARE(reopened.document()->filePath(), path);
    QCOMPARE(reopened.document()->diagnostics().size(), w.document()->diagnostics().size());
  }

  void validationIsLocatedUnderTheModeThatIsWrong() {
    ProjectDocument doc;
    QVERIFY(doc.diagnostics().empty());
    // Mode 7 (index 6) heats the battery: LCC -> BAT, RAD1 -> CHL. Without
    // any heat transfer the mode is empty, which the loader rejects.
    doc.edit("clear", [](Project& p) { p.modes[6].edges.clear(); });
    QVERIFY(!doc.diagnostics().empty());
    QVERIFY(!doc.diagnosticsUnder("/modes/6").empty());
    QVERIFY(doc.diagnosticsUnder("/modes/5").empty());
    QVERIFY(doc.diagnosticsUnder("/modes/60").empty());  // prefix match stops at the index
    doc.undoStack()->undo();
    QVERIFY(doc.diagnostics().empty());
  }

  void removingAComponentRenumbersLaterComponentsInModes() {
    Project p = defaultProject();
    QCOMPARE(p.components[2].id, std::string("CAB"));
    // Mode 1: LCC->CAB, LCC->BAT, RAD1->CHL = (0,2), (0,3), (5,1).
    QCOMPARE(p.modes[0].edges.size(), std::size_t{3});
    removeComponent(p, 2);
    QCOMPARE(p.components.size(), std::size_t{6});
    const std::vector<HeatTransfer> expected{{0, 2}, {4, 1}};  // LCC->BAT, RAD1->CHL
    QVERIFY(p.modes[0].edges == expected);
    QCOMPARE(p.components[2].id, std::string("BAT"));
    QCOMPARE(p.pumpPriority, (std::vector<std::string>{"CHL", "LCC", "RAD2", "DT"}));
  }

  void removingAPumpedComponentDropsItsPriority() {
    Project p = defaultProject();
    removeComponent(p, p.componentIndex("CHL"));
    QCOMPARE(p.pumpPriority, (std::vector<std::string>{"LCC", "RAD2", "DT"}));
  }

  void addRenameAndPumpKeepPriorityConsistent() {
    Project p = defaultProject();
    const int a = addComponent(p, ComponentKind::HeatSource);
    const int b = addComponent(p, ComponentKind::Heater);
    QCOMPARE(p.components[a].id, std::string("NEW1"));
    QCOMPARE(p.components[b].id, std::string("NEW2"));
    setComponentPump(p, a, true);
    QVERIFY(p.components[a].pump.has_value());
    QCOMPARE(p.pumpPriority.back(), std::string("NEW1"));
    renameComponent(p, a, "INV");
    QCOMPARE(p.pumpPriority.back(), std::string("INV"));
    setComponentPump(p, a, false);
    QCOMPARE(p.pumpPriority, (std::vector<std::string>{"CHL", "LCC", "RAD2", "DT"}));
    // The edited project still loads: a round trip through the file format.
    try {
      QVERIFY(parseProject(serializeProject(p), "t") == p);
    } catch (const InputError& e) {
      QFAIL(formatDiagnostics(e.diagnostics()).c_str());
    }
  }
};

QTEST_MAIN(DocumentTest)
#include "test_ui_document.moc"
