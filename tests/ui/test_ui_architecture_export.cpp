// File → Export Architecture… and Edit → Copy Drawing as SVG/PNG driven by
// real key and mouse events: the file written (its name from the test hook
// in place of the dialog) is the drawing of the mode the view shows, with one
// valve symbol per valve and the mode's closed valves grey; GraphML and CSV
// by their extension; a bad extension writes nothing; the clipboard holds
// the SVG and the PNG.
#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>
#include <numeric>

#include "core/enumerate/Enumerator.h"
#include "core/model/ProjectFile.h"
#include "core/valves/ValvePlacer.h"
#include "tests/ui/UiTestSupport.h"
#include "ui/main/MainWindow.h"
#include "ui/results/ArchitectureViewPanel.h"
#include "ui/study/StudyResults.h"

using namespace tmsarch;
using namespace tmsarch::ui;

namespace {

ArchitectureResult placedArchitecture(const Project& p, const std::vector<int>& order, const std::string& id) {
  ArchitectureResult r;
  r.arch = architectureFromSequence(p, order, BranchPolicy::First);
  placeValves(p, r.arch);
  r.arch.id = id;
  return r;
}

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Valve symbols in an SVG by class: {all, closed}.
std::pair<int, int> valveSymbols(const QByteArray& svg) {
  QXmlStreamReader xml(svg);
  int all = 0, closed = 0;
  while (!xml.atEnd())
    if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("path")) {
      const QString cls = xml.attributes().value(QLatin1String("class")).toString();
      if (cls.startsWith(QLatin1String("valve-symbol"))) ++all;
      if (cls == QLatin1String("valve-symbol closed")) ++closed;
    }
  return xml.hasError() ? std::make_pair(-1, -1) : std::make_pair(all, closed);
}

// Opens a menu of the menu bar with the mouse and clicks one of its actions.
void clickMenuItem(QMainWindow& w, const QString& menuTitle, QAction* action) {
  QMenuBar* bar = w.menuBar();
  QAction* menuAction = nullptr;
  for (QAction* a : bar->actions())
    if (a->text() == menuTitle) menuAction = a;
  QVERIFY2(menuAction, qPrintable(menuTitle));
  QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, bar->actionGeometry(menuAction).center());
  QMenu* menu = menuAction->menu();
  QTRY_VERIFY(menu->isVisible());
  QTest::mouseClick(menu, Qt::LeftButton, Qt::NoModifier, menu->actionGeometry(action).center());
  QTRY_VERIFY(!menu->isVisible());
}

}  // namespace

class ArchitectureExportTest : public QObject {
  Q_OBJECT
 private:
  MainWindow* window_ = nullptr;
  Project project_;
  QTemporaryDir dir_;
  QString nextFile_;

  int valves(int row) const {
    const Architecture& a = window_->results()->at(row)->arch;
    return static_cast<int>(std::count_if(a.lines.begin(), a.lines.end(), [](const ArchLine& l) { return l.valve; }));
  }

 private slots:
  void initTestCase() {
    test::isolateSettings();
    project_ = defaultProject();
    window_ = new MainWindow;
    window_->setQuietErrors(true);
    window_->setArchitectureExportFileName([this] { return nextFile_; });
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    window_->tabs()->setCurrentIndex(MainWindow::ResultsTab);
    std::vector<int> forward(project_.modes.size()), backward;
    std::iota(forward.begin(), forward.end(), 1);
    backward.assign(forward.rbegin(), forward.rend());
    QVERIFY(!window_->exportArchitectureAction()->isEnabled());  // nothing selected yet
    window_->results()->begin(project_);
    window_->results()->add(placedArchitecture(project_, forward, "arch-001"));
    window_->results()->add(placedArchitecture(project_, backward, "arch-002"));
    window_->selection()->setCurrent(0);
    QVERIFY(window_->exportArchitectureAction()->isEnabled());
  }

  void cleanupTestCase() { delete window_; }

  void exportsTheModeShownAsSvgWithItsValveSymbols() {
    MainWindow& w = *window_;
    const Architecture& a = w.results()->at(0)->arch;
    int modeIndex = -1;
    for (int m = 0; m < static_cast<int>(a.modes.size()) && modeIndex < 0; ++m)
      if (!a.modes[m].closedValves.empty()) modeIndex = m;
    QVERIFY(modeIndex >= 0);
    ArchitectureViewPanel* view = w.architectureView();
    view->modeSelector()->setFocus();
    for (int i = 0; i <= modeIndex; ++i) QTest::keyClick(view->modeSelector(), Qt::Key_Down);
    QCOMPARE(view->shownMode(), modeIndex);

    nextFile_ = dir_.filePath("drawing.svg");
    QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier | Qt::ShiftModifier);  // File → Export Architecture…
    const QByteArray svg = readAll(nextFile_);
    QVERIFY2(!svg.isEmpty(), qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(svg.contains(QByteArray("mode ") + QByteArray::number(a.modes[modeIndex].mode) + "</text>"));
    const auto [all, closed] = valveSymbols(svg);
    QCOMPARE(all, valves(0));
    QCOMPARE(closed, static_cast<int>(a.modes[modeIndex].closedValves.size()));
    // Flow arrow heads: Graphviz draws them as polygons inside the line's group.
    const QRegularExpression arrow(QStringLiteral("class=\"edge line[^\"]*\">(?:(?!</g>).)*<polygon"),
                                   QRegularExpression::DotMatchesEverythingOption);
    QVERIFY(arrow.match(QString::fromUtf8(svg)).hasMatch());
    QCOMPARE(w.statusBar()->currentMessage(), QStringLiteral("Architecture written to %1").arg(nextFile_));
  }

  void exportsGraphmlAndPngFromTheMenu() {
    MainWindow& w = *window_;
    nextFile_ = dir_.filePath("graph.graphml");
    clickMenuItem(w, QStringLiteral("&File"), w.exportArchitectureAction());
    const QByteArray graphml = readAll(nextFile_);
    for (const Mode& m : project_.modes)
      QVERIFY(graphml.contains(QByteArray("attr.name=\"mode_") + QByteArray::number(m.number) + "_open\""));
    nextFile_ = dir_.filePath("drawing.png");
    clickMenuItem(w, QStringLiteral("&File"), w.exportArchitectureAction());
    QCOMPARE(readAll(nextFile_).left(8), QByteArray("\x89PNG\r\n\x1a\n", 8));
  }

  void comparedArchitectureIsWrittenBeside() {
    MainWindow& w = *window_;
    w.selection()->setCompare(1);
    nextFile_ = dir_.filePath("pair.csv");
    QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier | Qt::ShiftModifier);
    for (const char* id : {"arch-001", "arch-002"}) {
      const QByteArray csv = readAll(dir_.filePath(QStringLiteral("pair-%1.csv").arg(QLatin1String(id))));
      QVERIFY2(csv.startsWith("line,id,from,to,length_m,valve,valve_id,closed_in,mode_1,"), id);
    }
    QVERIFY(!QFile::exists(nextFile_));
    w.selection()->setCompare(-1);
  }

  void unknownExtensionWritesNothingAndSaysWhy() {
    MainWindow& w = *window_;
    nextFile_ = dir_.filePath("drawing.jpg");
    QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(!QFile::exists(nextFile_));
    QCOMPARE(w.statusBar()->currentMessage(),
             QStringLiteral("%1: the file name must end in .svg, .png, .dot, .graphml or .csv").arg(nextFile_));
  }

  void copiesTheDrawingAsSvgAndPng() {
    MainWindow& w = *window_;
    QApplication::clipboard()->clear();
    clickMenuItem(w, QStringLiteral("&Edit"), w.copySvgAction());
    const QMimeData* mime = QApplication::clipboard()->mimeData();
    QVERIFY(mime);
    const QByteArray svg = mime->data(QStringLiteral("image/svg+xml"));
    QCOMPARE(valveSymbols(svg).first, valves(0));
    clickMenuItem(w, QStringLiteral("&Edit"), w.copyPngAction());
    const QImage image = QApplication::clipboard()->image();
    QVERIFY(!image.isNull());
    QVERIFY(image.width() > 100 && image.height() > 100);
  }
};

QTEST_MAIN(ArchitectureExportTest)
#include "test_ui_architecture_export.moc"
