// The objective edited term by term in the Study tab with real mouse and key
// events (docs/method.md#objective): a term is added, its weight changed, a
// fixed reference chosen and typed; each is one undoable edit and Ctrl+Z
// restores the objective before it; a preset replaces custom terms; a weight
// or reference that is no number above 0, a quantity that is a term already
// and the removal of the last term are refused with the reason and leave the
// project unchanged; the scenarios it reads are ticked in a list that says
// what none ticked means; and the edited objective survives saving and
// reopening the project file.
#include <QAbstractItemView>
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTimer>
#include <QUndoStack>
#include <functional>
#include <memory>

#include "core/model/ProjectFile.h"
#include "tests/ui/UiTestSupport.h"
#include "ui/document/ProjectDocument.h"
#include "ui/main/MainWindow.h"
#include "ui/study/ObjectiveEditor.h"
#include "ui/study/ObjectiveScenarioList.h"
#include "ui/study/ObjectiveTermTable.h"
#include "ui/study/StudySettingsForm.h"
#include "ui/widgets/InputNote.h"

using namespace tmsarch;
using namespace tmsarch::ui;

namespace {

// Opens the list of a combo box and clicks the item holding `data`.
void chooseWithMouse(QComboBox* box, const QString& data) {
  const int target = box->findData(data);
  QVERIFY2(target >= 0, qPrintable(data));
  box->showPopup();
  QAbstractItemView* view = box->view();
  QTRY_VERIFY(view->isVisible());
  const QModelIndex index = view->model()->index(target, 0);
  view->scrollTo(index);
  QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::NoModifier, view->visualRect(index).center());
  QTRY_VERIFY(!view->isVisible());
  QCOMPARE(box->currentIndex(), target);
}

// Runs `handle` on the next modal dialog once it is shown.
void onNextModal(const std::function<void(QWidget*)>& handle) {
  auto* poll = new QTimer;
  auto tries = std::make_shared<int>(0);
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, [poll, tries, handle] {
    QWidget* modal = QApplication::activeModalWidget();
    if ((modal && modal->isVisible()) || ++*tries > 1500) {
      poll->stop();
      poll->deleteLater();
      if (modal) handle(modal);
    }
  });
  poll->start();
}

void chooseIndexByKeyboard(QComboBox* box, int index) {
  box->setFocus();
  while (box->currentIndex() < index) QTest::keyClick(box, Qt::Key_Down);
  while (box->currentIndex() > index) QTest::keyClick(box, Qt::Key_Up);
}

// Types into the cell editor that has the focus, replacing its text, and
// commits with Return.
void typeIntoOpenEditor(QTableWidget* table, const QString& text) {
  QWidget* editor = QApplication::focusWidget();
  QVERIFY(editor && editor != table && table->isAncestorOf(editor));
  QTest::keyClick(editor, Qt::Key_End);
  QTest::keyClick(editor, Qt::Key_Home, Qt::ShiftModifier);
  QTest::keyClicks(editor, text);
  QTest::keyClick(editor, Qt::Key_Return);
  QCoreApplication::processEvents();
}

void clickCell(QTableWidget* table, int row, int column) {
  QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier,
                    table->visualItemRect(table->item(row, column)).center());
}

ObjectiveSpec objectiveNow(MainWindow& w) {
  return objectiveOf(w.document()->project());
}

}  // namespace

class ObjectiveTest : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<MainWindow> window_;

  ObjectiveEditor* editor() const { return window_->studySettings()->objectiveEditor(); }
  ObjectiveTermTable* table() const { return editor()->terms(); }

 private slots:
  void initTestCase() { test::isolateSettings(); }

  // A fresh window on the default project (the equal-service preset) for
  // every test, at the size of a small laptop screen.
  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->setQuietErrors(true);
    window_->setUnsavedChangesPrompt([] { return QMessageBox::Discard; });
    window_->resize(1280, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    window_->tabs()->setCurrentIndex(MainWindow::StudyTab);
    QCOMPARE(objectiveNow(*window_), equalServiceObjective());
  }

  void cleanup() {
    window_->document()->undoStack()->setClean();
    window_.reset();
  }

  void theTableShowsTheTermsInWordsWithTheirDirection() {
    QCOMPARE(table()->rowCount(), 3);
    QCOMPARE(table()->metricChoice(0)->currentText(), QString("energy [kWh]"));
    QCOMPARE(table()->metricChoice(1)->currentText(), QString("time to comfort [s]"));
    QCOMPARE(table()->metricChoice(2)->currentText(), QString("pack outside its target, integrated [K·h]"));
    for (int r = 0; r < 3; ++r) {
      QCOMPARE(table()->item(r, ObjectiveTermTable::Better)->text(), QString("lower"));
      QCOMPARE(table()->item(r, ObjectiveTermTable::Weight)->text(), QString("1"));
      QCOMPARE(table()->divisorChoice(r)->currentIndex(), int(ObjectiveTermTable::Largest));
    }
    // The choices are exactly the quantities a term may name.
    QCOMPARE(table()->metricChoice(0)->count(), 17);
    QCOMPARE(editor()->presetChoice()->currentData().toString(), QString("equal-service"));
    QCOMPARE(editor()->formula()->text(),
             QString("j = energy_kWh/max + t_heat_s/max + battery_deficit_Kh/max, over dynamic-winter"));
  }

  void aTermIsAddedWeightedAndGivenAFixedReferenceEachUndoable() {
    MainWindow& w = *window_;
    QUndoStack* undo = w.document()->undoStack();
    const int steps = undo->count();
    // Add term: the first quantity that is no term yet, the mean COP, better higher.
    QTest::mouseClick(editor()->addTermButton(), Qt::LeftButton);
    ObjectiveSpec spec = objectiveNow(w);
    QCOMPARE(spec.terms.size(), std::size_t(4));
    QCOMPARE(spec.terms[3], (ObjectiveTerm{"mean_cop", 1, std::nullopt}));
    QCOMPARE(spec.preset, std::string());
    QCOMPARE(table()->rowCount(), 4);
    QCOMPARE(table()->item(3, ObjectiveTermTable::Better)->text(), QString("higher"));
    QCOMPARE(editor()->presetChoice()->currentText(), QString("custom: the terms below"));
    // A term better higher subtracts, and the formula says so.
    QVERIFY2(editor()->formula()->text().contains("battery_deficit_Kh/max − mean_cop/max"),
             qPrintable(editor()->formula()->text()));
    QCOMPARE(undo->count(), steps + 1);
    QCOMPARE(undo->undoText(), QString("Add objective term"));

    // Its weight, typed in the cell.
    test::typeIntoCell(table(), 3, ObjectiveTermTable::Weight, "0.5");
    QCOMPARE(objectiveNow(w).terms[3].weight, 0.5);
    QCOMPARE(table()->item(3, ObjectiveTermTable::Weight)->text(), QString("0.5"));
    QVERIFY2(editor()->formula()->text().contains("− 0.5 × mean_cop/max"), qPrintable(editor()->formula()->text()));
    QCOMPARE(undo->undoText(), QString("Change objective weight"));

    // Energy divided by a fixed 2.5 kWh: chosen in its row, then typed.
    QComboBox* divisor = table()->divisorChoice(0);
    QCOMPARE(divisor->itemText(ObjectiveTermTable::Fixed), QString("a fixed value, in kWh"));
    chooseIndexByKeyboard(divisor, ObjectiveTermTable::Fixed);
    QCOMPARE(objectiveNow(w).terms[0].reference, std::optional<double>(1.0));
    QCOMPARE(undo->undoText(), QString("Change objective normalisation"));
    // The cell opens for the value: it is typed straight away.
    typeIntoOpenEditor(table(), "2.5");
    QCOMPARE(objectiveNow(w).terms[0].reference, std::optional<double>(2.5));
    QCOMPARE(table()->item(0, ObjectiveTermTable::Reference)->text(), QString("2.5"));
    QCOMPARE(editor()->formula()->text(),
             QString("j = energy_kWh/2.5 + t_heat_s/max + battery_deficit_Kh/max − 0.5 × mean_cop/max, over "
                     "dynamic-winter"));
    QCOMPARE(undo->count(), steps + 4);

    // Ctrl+Z undoes one step at a time, back to the preset.
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(objectiveNow(w).terms[0].reference, std::optional<double>(1.0));
    QCOMPARE(table()->item(0, ObjectiveTermTable::Reference)->text(), QString("1"));
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(!objectiveNow(w).terms[0].reference);
    QCOMPARE(table()->divisorChoice(0)->currentIndex(), int(ObjectiveTermTable::Largest));
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(objectiveNow(w).terms[3].weight, 1.0);
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(objectiveNow(w), equalServiceObjective());
    QCOMPARE(table()->rowCount(), 3);
    QCOMPARE(editor()->presetChoice()->currentData().toString(), QString("equal-service"));
    QCOMPARE(editor()->presetChoice()->findData(QString()), -1);  // "custom" is gone with the custom terms
  }

  void aQuantityIsChangedAndAPresetReplacesCustomTerms() {
    MainWindow& w = *window_;
    // The pack's deficit becomes the drivetrain's.
    chooseWithMouse(table()->metricChoice(2), "drivetrain_deficit_Kh");
    QCOMPARE(objectiveNow(w).terms[2], (ObjectiveTerm{"drivetrain_deficit_Kh", 1, std::nullopt}));
    QCOMPARE(editor()->presetChoice()->currentText(), QString("custom: the terms below"));
    // The paper's Eq. 9, chosen in the preset list, replaces all three terms.
    chooseWithMouse(editor()->presetChoice(), "paper-eq9");
    QCOMPARE(objectiveNow(w), paperEq9Objective());
    QCOMPARE(table()->rowCount(), 2);
    QCOMPARE(table()->metricChoice(1)->currentData().toString(), QString("t_heat_s"));
    QCOMPARE(editor()->formula()->text(), QString("j = energy_kWh/max + t_heat_s/max, over dynamic-winter"));
    QCOMPARE(w.document()->undoStack()->undoText(), QString("Change objective"));
    // Undo brings the custom terms back.
    w.document()->undoStack()->undo();
    QCOMPARE(objectiveNow(w).terms.size(), std::size_t(3));
    QCOMPARE(objectiveNow(w).terms[2].metric, std::string("drivetrain_deficit_Kh"));
    QCOMPARE(editor()->presetChoice()->currentText(), QString("custom: the terms below"));
  }

  void refusedValuesLeaveTheProjectUnchanged() {
    MainWindow& w = *window_;
    const Project before = w.document()->project();
    const int steps = w.document()->undoStack()->count();
    InputNote* note = editor()->inputNote();
    const struct {
      int column;
      const char* typed;
      const char* says;
    } refusals[] = {
        {ObjectiveTermTable::Weight, "nan",
         "the weight of time to comfort [s] must be a number above 0 and at most "
         "1 000 000; \u201cnan\u201d was typed, 1 is kept."},
        {ObjectiveTermTable::Weight, "inf", "\u201cinf\u201d was typed, 1 is kept."},
        {ObjectiveTermTable::Weight, "-2", "\u201c-2\u201d was typed, 1 is kept."},
        {ObjectiveTermTable::Weight, "0", "\u201c0\u201d was typed, 1 is kept."},
        {ObjectiveTermTable::Weight, "2,5", "\u201c2,5\u201d was typed, 1 is kept."},
        {ObjectiveTermTable::Weight, "much", "\u201cmuch\u201d was typed, 1 is kept."},
    };
    for (const auto& r : refusals) {
      test::typeIntoCell(table(), 1, r.column, r.typed);
      QCOMPARE(note->kind(), InputNote::Kind::Refused);
      QVERIFY2(note->text().contains(QString::fromUtf8(r.says)), qPrintable(note->text()));
      QVERIFY(w.document()->project() == before);
      QCOMPARE(w.document()->undoStack()->count(), steps);
      // The cell shows the stored value again.
      QTRY_COMPARE(table()->item(1, r.column)->text(), QString("1"));
    }
    // A fixed reference of 0 or NaN is refused too (the fixed value itself is one edit).
    chooseIndexByKeyboard(table()->divisorChoice(1), ObjectiveTermTable::Fixed);
    const Project fixed = w.document()->project();
    for (const char* typed : {"0", "nan", "-1e3"}) {
      test::typeIntoCell(table(), 1, ObjectiveTermTable::Reference, typed);
      QCOMPARE(note->kind(), InputNote::Kind::Refused);
      QVERIFY2(note->text().contains("the fixed value that time to comfort [s] is divided by must be a number "
                                     "above 0, in s"),
               qPrintable(note->text()));
      QVERIFY(w.document()->project() == fixed);
      QTRY_COMPARE(table()->item(1, ObjectiveTermTable::Reference)->text(), QString("1"));
    }
    w.document()->undoStack()->undo();
    QVERIFY(w.document()->project() == before);

    // A quantity that is a term already: energy, one step up the list.
    table()->metricChoice(1)->setFocus();
    QTest::keyClick(table()->metricChoice(1), Qt::Key_Up);
    QCOMPARE(note->kind(), InputNote::Kind::Refused);
    QVERIFY2(note->text().contains("energy [kWh] is a term already"), qPrintable(note->text()));
    QVERIFY(w.document()->project() == before);
    QCOMPARE(table()->metricChoice(1)->currentData().toString(), QString("t_heat_s"));

    // Removing terms down to the last one: the last stays.
    for (int left = 3; left > 1; --left) {
      clickCell(table(), 0, ObjectiveTermTable::Weight);
      QTest::mouseClick(editor()->removeTermButton(), Qt::LeftButton);
      QCOMPARE(objectiveNow(w).terms.size(), std::size_t(left - 1));
      QCOMPARE(note->kind(), InputNote::Kind::Removed);
    }
    QCOMPARE(objectiveNow(w).terms, (std::vector<ObjectiveTerm>{{"battery_deficit_Kh", 1, std::nullopt}}));
    const Project lastTerm = w.document()->project();
    clickCell(table(), 0, ObjectiveTermTable::Weight);
    QTest::mouseClick(editor()->removeTermButton(), Qt::LeftButton);
    QCOMPARE(note->kind(), InputNote::Kind::Refused);
    QVERIFY2(note->text().contains("the objective needs at least one term"), qPrintable(note->text()));
    QVERIFY(w.document()->project() == lastTerm);
    QCOMPARE(table()->rowCount(), 1);
  }

  void theScenariosItReadsAreTickedAndNoneMeansTheDynamicOnes() {
    MainWindow& w = *window_;
    QListWidget* list = editor()->scenarios()->list();
    QCOMPARE(list->count(), 13);
    for (int i = 0; i < list->count(); ++i) QCOMPARE(list->item(i)->checkState(), Qt::Unchecked);
    QCOMPARE(editor()->scenarios()->hint()->text(),
             QString("None ticked: it reads the dynamic scenarios (dynamic-winter), the default."));
    QCOMPARE(list->item(12)->text(), QString("dynamic-winter (dynamic)"));
    // Tick fixed-mode-1 (a click on the row, then Space) and the winter test.
    for (int row : {0, 12}) {
      list->scrollToItem(list->item(row));
      QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier,
                        list->visualItemRect(list->item(row)).center());
      QTest::keyClick(list, Qt::Key_Space);
    }
    QCOMPARE(objectiveNow(w).scenarios, (std::vector<std::string>{"fixed-mode-1", "dynamic-winter"}));
    QCOMPARE(editor()->scenarios()->hint()->text(), QString("It reads the ticked scenarios."));
    QVERIFY2(editor()->formula()->text().endsWith("over fixed-mode-1, dynamic-winter"),
             qPrintable(editor()->formula()->text()));
    // Scenarios are no term: the preset still names the terms.
    QCOMPARE(editor()->presetChoice()->currentData().toString(), QString("equal-service"));
    QCOMPARE(w.document()->undoStack()->undoText(), QString("Change objective scenarios"));
    w.document()->undoStack()->undo();
    QCOMPARE(objectiveNow(w).scenarios, std::vector<std::string>{"fixed-mode-1"});
    QCOMPARE(list->item(0)->checkState(), Qt::Checked);
    QCOMPARE(list->item(12)->checkState(), Qt::Unchecked);
  }

  // Saved and opened again, in core and in a new window.
  void theEditedObjectiveSurvivesSaveAndReopen() {
    MainWindow& w = *window_;
    QTest::mouseClick(editor()->addTermButton(), Qt::LeftButton);
    test::typeIntoCell(table(), 3, ObjectiveTermTable::Weight, "1 500");
    QCOMPARE(objectiveNow(w).terms[3].weight, 1500.0);
    chooseIndexByKeyboard(table()->divisorChoice(1), ObjectiveTermTable::Fixed);
    typeIntoOpenEditor(table(), "900");
    QListWidget* list = editor()->scenarios()->list();
    QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, list->visualItemRect(list->item(0)).center());
    QTest::keyClick(list, Qt::Key_Space);
    ObjectiveSpec expected = equalServiceObjective();
    expected.preset.clear();
    expected.terms[1].reference = 900;
    expected.terms.push_back({"mean_cop", 1500, std::nullopt});
    expected.scenarios = {"fixed-mode-1"};
    QCOMPARE(objectiveNow(w), expected);

    QTemporaryDir dir;
    const QString path = dir.filePath("edited.json");
    QVERIFY(w.saveProjectTo(path));
    QCOMPARE(loadProject(path.toStdString()).objective, std::optional<ObjectiveSpec>(expected));
    MainWindow again;
    again.setQuietErrors(true);
    QVERIFY(again.openProject(path));
    QCOMPARE(again.document()->project().objective, std::optional<ObjectiveSpec>(expected));
    ObjectiveEditor* shown = again.studySettings()->objectiveEditor();
    QCOMPARE(shown->terms()->rowCount(), 4);
    QCOMPARE(shown->terms()->item(3, ObjectiveTermTable::Weight)->text(), QString("1500"));
    QCOMPARE(shown->terms()->item(1, ObjectiveTermTable::Reference)->text(), QString("900"));
    QCOMPARE(shown->scenarios()->list()->item(0)->checkState(), Qt::Checked);
    QCOMPARE(shown->formula()->text(), QString("j = energy_kWh/max + t_heat_s/900 + battery_deficit_Kh/max − 1500 × "
                                               "mean_cop/max, over fixed-mode-1"));
  }

  // F1 in the objective editor opens the guide at the objective.
  void f1InTheEditorOpensTheGuideAtTheObjective() {
    clickCell(table(), 0, ObjectiveTermTable::Better);
    QVERIFY(editor()->isAncestorOf(QApplication::focusWidget()));
    QString top;
    onNextModal([&](QWidget* modal) {
      if (auto* browser = modal->findChild<QTextBrowser*>())
        top = browser->cursorForPosition(QPoint(4, 4)).block().text();
      QTest::keyClick(modal, Qt::Key_Escape);
    });
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_F1);
    QCOMPARE(top, QString("The objective"));
  }
};

QTEST_MAIN(ObjectiveTest)
#include "test_ui_objective.moc"
