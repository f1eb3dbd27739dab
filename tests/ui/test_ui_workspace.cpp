// The Results tab as a workspace of panels, driven with real mouse events:
// a panel is maximised and restored, floated and docked again, closed, and
// the arrangement comes back at the next start until Reset Layout; the
// comparison's drawings take half the panel each, fold the table away and
// zoom together; the drawing fits on open and on its button, zooms about the
// cursor with the plain wheel and has a legend of the loops it shows; and at
// 1280 x 800 no label, button or chart axis title of any panel is cut.
#include <qcustomplot.h>
#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMouseEvent>
#include <QPaintDevice>
#include <QPaintEngine>
#include <QPainter>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QTableView>
#include <QTest>
#include <QToolButton>
#include <QWheelEvent>

#include "core/study/Study.h"
#include "tests/ui/UiTestSupport.h"
#include "ui/document/ProjectDocument.h"
#include "ui/main/MainWindow.h"
#include "ui/main/ResultsWorkspace.h"
#include "ui/results/ArchitectureScene.h"
#include "ui/results/ArchitectureTableModel.h"
#include "ui/results/ArchitectureTablePanel.h"
#include "ui/results/ArchitectureViewPanel.h"
#include "ui/results/ComparisonPanel.h"
#include "ui/results/DiscoveryPanel.h"
#include "ui/results/DrawingLegend.h"
#include "ui/results/ExplanationPanel.h"
#include "ui/results/ExplorePanel.h"
#include "ui/results/FrontStepsPanel.h"
#include "ui/results/MetricBrushes.h"
#include "ui/results/ParallelCoordinatesView.h"
#include "ui/results/ParetoChart.h"
#include "ui/results/PremiseBanner.h"
#include "ui/results/TimeSeriesPanel.h"
#include "ui/study/StudyResults.h"
#include "ui/widgets/ZoomableGraphicsView.h"

using namespace tmsarch;
using namespace tmsarch::ui;

namespace {

QPoint tableCell(ArchitectureTablePanel* panel, int sourceRow) {
  const QModelIndex shown = panel->proxy()->mapFromSource(panel->proxy()->sourceModel()->index(sourceRow, 0));
  panel->table()->scrollTo(shown);
  return panel->table()->visualRect(shown).center();
}

void wheel(QWidget* widget, QPoint at, int steps) {
  QWheelEvent event(QPointF(at), QPointF(widget->mapToGlobal(at)), QPoint(), QPoint(0, 120 * steps), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(widget, &event);
}

// The whole scene's items are inside the view's viewport.
bool showsEverything(ZoomableGraphicsView* view) {
  const QRectF items = view->scene()->itemsBoundingRect();
  const QRect shown = view->mapFromScene(items).boundingRect();
  return view->viewport()->rect().adjusted(-1, -1, 1, 1).contains(shown);
}

// A viewport point over no item (where a drag pans rather than moves a node).
QPoint emptySpot(QGraphicsView* view) {
  const QRect r = view->viewport()->rect();
  for (int y = r.height() / 3; y < r.height() * 2 / 3; y += 7)
    for (int x = r.width() / 3; x < r.width() * 2 / 3; x += 7)
      if (!view->itemAt(QPoint(x, y))) return {x, y};
  return r.center();
}

// A left-button drag on a viewport: press, moves with the button held, release.
void dragOn(QWidget* viewport, QPoint from, QPoint to) {
  QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, from);
  for (int i = 1; i <= 5; ++i) {
    const QPointF at = from + (to - from) * i / 5;
    QMouseEvent move(QEvent::MouseMove, at, viewport->mapToGlobal(at), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(viewport, &move);
  }
  QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, to);
}

// The title bar of a dock (where a drag or a double click takes it).
QWidget* titleBar(QDockWidget* dock) {
  return dock->titleBarWidget();
}

// A paint device that draws nothing and keeps every line of text painted on
// it with the clip it was painted under, in device pixels: a widget that
// paints its own labels cuts one when a line falls outside its clip (the
// rectangle drawText was given) or outside the widget.
class TextRecorder : public QPaintDevice {
 public:
  struct Line {
    QString text;
    QRectF box;
    QRectF clip;  // empty when the painter did not clip
  };

  explicit TextRecorder(const QWidget* like) : like_(like), engine_(this) {}
  QPaintEngine* paintEngine() const override { return &engine_; }
  const std::vector<Line>& lines() const { return lines_; }

 protected:
  int metric(PaintDeviceMetric m) const override {
    switch (m) {
      case PdmDevicePixelRatio: return 1;
      case PdmDevicePixelRatioScaled: return static_cast<int>(devicePixelRatioFScale());
      // Size, depth and DPI of the widget rendered.
      case PdmWidth: return like_->width();
      case PdmHeight: return like_->height();
      case PdmWidthMM: return like_->widthMM();
      case PdmHeightMM: return like_->heightMM();
      case PdmNumColors: return like_->colorCount();
      case PdmDepth: return like_->depth();
      case PdmDpiX: return like_->logicalDpiX();
      case PdmDpiY: return like_->logicalDpiY();
      case PdmPhysicalDpiX: return like_->physicalDpiX();
      case PdmPhysicalDpiY: return like_->physicalDpiY();
    }
    return 0;
  }

 private:
  class Engine : public QPaintEngine {
   public:
    explicit Engine(TextRecorder* owner) : QPaintEngine(QPaintEngine::AllFeatures), owner_(owner) {}
    bool begin(QPaintDevice*) override { return true; }
    bool end() override { return true; }
    void updateState(const QPaintEngineState&) override {}
    void drawPixmap(const QRectF&, const QPixmap&, const QRectF&) override {}
    void drawPath(const QPainterPath&) override {}
    void drawPolygon(const QPointF*, int, PolygonDrawMode) override {}
    void drawTextItem(const QPointF& at, const QTextItem& item) override {
      const QTransform t = painter()->transform();
      const QRectF box(at.x(), at.y() - item.ascent(), item.width(), item.ascent() + item.descent());
      owner_->lines_.push_back({item.text(), t.mapRect(box),
                                painter()->hasClipping() ? t.mapRect(painter()->clipBoundingRect()) : QRectF()});
    }
    Type type() const override { return QPaintEngine::User; }

   private:
    TextRecorder* owner_;
  };

  const QWidget* like_;
  mutable Engine engine_;
  std::vector<Line> lines_;
};

// The painted lines of `widget` that its clip or its rectangle cut (1 px of
// slack for rounding).
QStringList cutLines(const TextRecorder& recorder, const QWidget* widget) {
  QStringList cut;
  const QRectF inside = QRectF(widget->rect()).adjusted(-1, -1, 1, 1);
  for (const TextRecorder::Line& l : recorder.lines()) {
    if (l.text.trimmed().isEmpty()) continue;
    if (!inside.contains(l.box))
      cut << QString("\"%1\" at %2,%3 %4x%5 px reaches past the %6x%7 px view")
                 .arg(l.text)
                 .arg(l.box.x())
                 .arg(l.box.y())
                 .arg(l.box.width())
                 .arg(l.box.height())
                 .arg(widget->width())
                 .arg(widget->height());
    else if (!l.clip.isEmpty() && !l.clip.adjusted(-1, -1, 1, 1).contains(l.box))
      cut << QString("\"%1\" at %2,%3 %4x%5 px is cut by its %6x%7 px box at %8,%9")
                 .arg(l.text)
                 .arg(l.box.x())
                 .arg(l.box.y())
                 .arg(l.box.width())
                 .arg(l.box.height())
                 .arg(l.clip.width())
                 .arg(l.clip.height())
                 .arg(l.clip.x())
                 .arg(l.clip.y());
  }
  return cut;
}

QStringList cutPaintedText(QWidget* widget) {
  TextRecorder recorder(widget);
  widget->render(&recorder);
  return cutLines(recorder, widget);
}

// A QCustomPlot paints its buffered pixmaps; toPainter draws its layers
// instead, each under the clip QCustomPlot gives it (a legend entry: its
// cell), so a squeezed legend entry is cut there as on screen.
struct PlotText {
  QStringList painted;
  QStringList cut;
};
PlotText plotText(QCustomPlot* plot) {
  TextRecorder recorder(plot);
  {
    QCPPainter painter(&recorder);
    plot->toPainter(&painter, plot->width(), plot->height());
  }
  PlotText out;
  for (const TextRecorder::Line& l : recorder.lines()) out.painted << l.text;
  out.cut = cutLines(recorder, plot);
  return out;
}

}  // namespace

class WorkspaceTest : public QObject {
  Q_OBJECT
 private:
  Project project_;
  StudyResult study_;
  int a_ = -1, b_ = -1;

  void open(MainWindow& w, int width = 1280, int height = 800, const StudyResult* study = nullptr) {
    w.setQuietErrors(true);
    w.setUnsavedChangesPrompt([] { return QMessageBox::Discard; });
    w.document()->edit("tiny study", [&](Project& q) { q = project_; });
    w.resize(width, height);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.tabs()->setCurrentIndex(MainWindow::ResultsTab);
    w.results()->begin(project_);
    w.results()->finish(study ? *study : study_);
    QTest::qWait(50);
  }

 private slots:
  void initTestCase() {
    test::isolateSettings();
    // A settings file of its own: the saved layouts written here must not
    // reach the other UI tests, which run beside this one.
    QCoreApplication::setApplicationName(QStringLiteral("tmsarch-ui-workspace-tests"));
    QSettings().clear();
    project_ = test::tinyStudyProject(5, 30);
    study_ = runStudy(project_);
    for (int r = 0; r < static_cast<int>(study_.architectures.size()); ++r) {
      if (!study_.architectures[static_cast<std::size_t>(r)].verified) continue;
      if (a_ < 0)
        a_ = r;
      else if (b_ < 0)
        b_ = r;
    }
    QVERIFY2(b_ >= 0, "the tiny study has fewer than two verified architectures");
  }

  void init() { QSettings().clear(); }

  void everyViewIsAPanel() {
    MainWindow w;
    open(w);
    ResultsWorkspace* ws = w.workspace();
    for (QWidget* panel : std::initializer_list<QWidget*>{w.architectureTable(), w.architectureView(), w.paretoChart(),
                                                          w.explore(), w.explanation(), w.frontSteps(), w.comparison(),
                                                          w.timeSeries(), w.discovery()}) {
      QDockWidget* dock = ws->dockOf(panel);
      QVERIFY2(dock, panel->metaObject()->className());
      QVERIFY(dock->features() & QDockWidget::DockWidgetClosable);
      QVERIFY(dock->features() & QDockWidget::DockWidgetMovable);
      QVERIFY(dock->features() & QDockWidget::DockWidgetFloatable);
      QVERIFY(ws->maximiseButton(panel));
    }
    // At 1280 x 800 the table, the drawing and the chart are all in view,
    // each with room; the time series is a tab beside the chart.
    for (QWidget* panel :
         std::initializer_list<QWidget*>{w.architectureTable(), w.architectureView(), w.paretoChart()}) {
      QVERIFY2(ws->isPanelInFront(panel), panel->metaObject()->className());
      QDockWidget* dock = ws->dockOf(panel);
      QVERIFY2(dock->height() >= 230 && dock->width() >= 500,
               qPrintable(QString("%1: %2 x %3").arg(dock->objectName()).arg(dock->width()).arg(dock->height())));
    }
    QVERIFY(ws->tabifiedDockWidgets(ws->dockOf(w.paretoChart())).contains(ws->dockOf(w.timeSeries())));
    // The table shows many rows.
    QTableView* table = w.architectureTable()->table();
    QVERIFY2(table->viewport()->height() / table->verticalHeader()->defaultSectionSize() >= 8,
             qPrintable(QString::number(table->viewport()->height())));
    // The drawing has the right column's height: a canvas of 25 valves and
    // 15 crossings reads at 360 px and up (under the time series it was 150).
    QVERIFY2(w.architectureView()->view()->height() >= 360,
             qPrintable(QString::number(w.architectureView()->view()->height())));
    // In front, the time series has the chart's room.
    ws->showPanel(w.timeSeries());
    QApplication::processEvents();
    QDockWidget* series = ws->dockOf(w.timeSeries());
    QVERIFY2(series->height() >= 300 && series->width() >= 500,
             qPrintable(QString("%1 x %2").arg(series->width()).arg(series->height())));
  }

  void aPanelIsMaximisedAndRestoredWithTheMouse() {
    MainWindow w;
    open(w);
    ResultsWorkspace* ws = w.workspace();
    QWidget* drawing = w.architectureView();
    QDockWidget* dock = ws->dockOf(drawing);
    const QSize before = dock->size();
    QToolButton* maximise = ws->maximiseButton(drawing);
    QTest::mouseClick(maximise, Qt::LeftButton);
    QCOMPARE(ws->maximisedPanel(), drawing);
    QTRY_VERIFY(dock->width() >= ws->width() * 9 / 10 && dock->height() >= ws->height() * 9 / 10);
    for (QDockWidget* other : ws->docks())
      if (other != dock) QVERIFY2(other->isHidden(), qPrintable(other->objectName()));
    // The same button restores every panel where it was.
    QTest::mouseClick(maximise, Qt::LeftButton);
    QVERIFY(!ws->maximisedPanel());
    for (QDockWidget* d : ws->docks()) QVERIFY2(!d->isHidden(), qPrintable(d->objectName()));
    QTRY_COMPARE(dock->size(), before);
    // A double click on a title maximises too.
    QTest::mouseDClick(titleBar(ws->dockOf(w.paretoChart())), Qt::LeftButton, Qt::NoModifier, QPoint(30, 8));
    QCOMPARE(ws->maximisedPanel(), static_cast<QWidget*>(w.paretoChart()));
    QTest::mouseClick(ws->maximiseButton(w.paretoChart()), Qt::LeftButton);
    QVERIFY(!ws->maximisedPanel());
  }

  void aPanelFloatsAndDocksAgainWithTheMouse() {
    MainWindow w;
    open(w);
    ResultsWorkspace* ws = w.workspace();
    QDockWidget* dock = ws->dockOf(w.discovery());
    auto* floatButton = titleBar(dock)->findChild<QToolButton*>(QStringLiteral("float"));
    QVERIFY(floatButton);
    QTest::mouseClick(floatButton, Qt::LeftButton);
    QVERIFY(dock->isFloating());
    // A double click on the floating panel's title docks it where it was.
    QTest::mouseDClick(titleBar(dock), Qt::LeftButton, Qt::NoModifier, QPoint(30, 8));
    QVERIFY(!dock->isFloating());
    QVERIFY(ws->tabifiedDockWidgets(dock).contains(ws->dockOf(w.architectureView())));
  }

  void aClosedPanelStaysClosedAtTheNextStartUntilResetLayout() {
    {
      MainWindow w;
      open(w);
      QDockWidget* dock = w.workspace()->dockOf(w.discovery());
      QTest::mouseClick(w.workspace()->closeButton(w.discovery()), Qt::LeftButton);
      QVERIFY(dock->isHidden());
      // The time series moved under the table, as a user would drag it.
      w.workspace()->splitDockWidget(w.workspace()->dockOf(w.architectureTable()),
                                     w.workspace()->dockOf(w.timeSeries()), Qt::Vertical);
      w.close();
    }
    MainWindow again;
    open(again);
    ResultsWorkspace* ws = again.workspace();
    QVERIFY(ws->dockOf(again.discovery())->isHidden());
    const QDockWidget* series = ws->dockOf(again.timeSeries());
    const QDockWidget* table = ws->dockOf(again.architectureTable());
    QDockWidget* pareto = ws->dockOf(again.paretoChart());
    QVERIFY2(std::abs(series->x() - table->x()) < 5 && series->y() > table->y(),
             qPrintable(QString("series at %1,%2, table at %3,%4")
                            .arg(series->x())
                            .arg(series->y())
                            .arg(table->x())
                            .arg(table->y())));
    // View > Reset Layout, from the menu with the mouse.
    QMenu* view = nullptr;
    for (QAction* a : again.menuBar()->actions())
      if (a->text() == "&View") view = a->menu();
    QVERIFY(view);
    again.menuBar()->setActiveAction(view->menuAction());
    QTRY_VERIFY(view->isVisible());
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, view->actionGeometry(again.resetLayoutAction()).center());
    QTRY_VERIFY(!ws->dockOf(again.discovery())->isHidden());
    QVERIFY(ws->tabifiedDockWidgets(ws->dockOf(again.discovery())).contains(ws->dockOf(again.architectureView())));
    // Back in its place at 1280 x 800: a tab beside the Pareto chart.
    QVERIFY(ws->tabifiedDockWidgets(pareto).contains(ws->dockOf(again.timeSeries())));
  }

  void theComparedDrawingsTakeHalfThePanelEachAndZoomTogether() {
    MainWindow w;
    open(w);
    ArchitectureTablePanel* panel = w.architectureTable();
    QTest::mouseClick(panel->table()->viewport(), Qt::LeftButton, Qt::NoModifier, tableCell(panel, a_));
    QTest::mouseClick(panel->table()->viewport(), Qt::LeftButton, Qt::ControlModifier, tableCell(panel, b_));
    ComparisonPanel* c = w.comparison();
    QVERIFY(w.workspace()->isPanelInFront(c));
    QTRY_VERIFY(!c->drawingPending());
    for (int side = 0; side < 2; ++side)
      QVERIFY2(c->view(side)->width() >= 0.45 * c->width(),
               qPrintable(QString("drawing %1: %2 of %3").arg(side).arg(c->view(side)->width()).arg(c->width())));
    const int foldedBefore = c->view(0)->height();
    QTest::mouseClick(c->tableFold(), Qt::LeftButton);
    QVERIFY(!c->table()->isVisible());
    QTRY_VERIFY(c->view(0)->height() > foldedBefore + 50);
    // Maximised, both drawings grow with the panel.
    QTest::mouseClick(w.workspace()->maximiseButton(c), Qt::LeftButton);
    QTRY_VERIFY(c->view(0)->width() >= 0.45 * w.workspace()->width());
    QVERIFY(c->view(1)->width() >= 0.45 * w.workspace()->width());
    // The wheel on the left drawing zooms the right one alike, and a drag pans both.
    ZoomableGraphicsView* left = c->view(0);
    ZoomableGraphicsView* right = c->view(1);
    wheel(left->viewport(), left->viewport()->rect().center(), 3);
    QVERIFY(std::abs(left->zoom() - right->zoom()) < 1e-9);
    QVERIFY(!right->fitsAutomatically());
    const QPointF centre = right->shownCentre();
    const QPoint from = emptySpot(left);
    const QPointF leftCentre = left->shownCentre();
    dragOn(left->viewport(), from, from + QPoint(60, 30));
    QVERIFY((left->shownCentre() - leftCentre).manhattanLength() > 10);
    QVERIFY2((right->shownCentre() - centre).manhattanLength() > 10, "the right drawing did not pan with the left");
    QVERIFY((right->shownCentre() - left->shownCentre()).manhattanLength() < 2);
    QTest::mouseClick(c->tableFold(), Qt::LeftButton);
    QVERIFY(c->table()->isVisible());
  }

  void theDrawingFitsZoomsAboutTheCursorAndHasALegend() {
    MainWindow w;
    open(w);
    ArchitectureViewPanel* panel = w.architectureView();
    QTest::mouseClick(w.architectureTable()->table()->viewport(), Qt::LeftButton, Qt::NoModifier,
                      tableCell(w.architectureTable(), a_));
    QTRY_VERIFY(!panel->drawingPending());
    ZoomableGraphicsView* view = panel->view();
    QVERIFY(showsEverything(view));  // fitted on open
    // The plain wheel zooms; the scene point under the cursor stays under it.
    const QPoint at = view->viewport()->rect().center() + QPoint(40, 20);
    const QPointF under = view->mapToScene(at);
    const double zoom = view->zoom();
    wheel(view->viewport(), at, 4);
    QVERIFY2(view->zoom() > zoom * 1.5, qPrintable(QString("zoom %1 -> %2").arg(zoom).arg(view->zoom())));
    QVERIFY2((view->mapToScene(at) - under).manhattanLength() < 3,
             qPrintable(QString("moved by %1").arg((view->mapToScene(at) - under).manhattanLength())));
    QVERIFY(!showsEverything(view));
    QTest::mouseClick(panel->fitButton(), Qt::LeftButton);
    QVERIFY(showsEverything(view));
    QVERIFY(view->fitsAutomatically());

    // A mode: the legend names a loop per group, in the colour the lines have.
    QComboBox* mode = panel->modeSelector();
    mode->setCurrentIndex(1);
    QTRY_VERIFY(!panel->drawingPending());
    const ArchitectureResult* r = w.results()->at(w.selection()->current());
    const ModeRouting& routing = r->arch.modes[0];
    int loops = 0;
    for (const DrawingLegend::Entry& e : panel->legend()->entries()) {
      if (e.mark != DrawingLegend::Mark::Loop) continue;
      ++loops;
      bool drawn = false;
      for (const DrawnLine& l : panel->scene()->lines()) drawn |= l.group >= 0 && l.colour == e.colour;
      QVERIFY2(drawn, qPrintable(e.text));
    }
    QCOMPARE(loops, static_cast<int>(routing.groups.size()));
    for (const QRect& rect : panel->legend()->entryRects(panel->legend()->width()))
      QVERIFY(panel->legend()->rect().contains(rect));
  }

  // All Metrics at 1280 x 800 in its default place, with a brushed range
  // on two axes: every axis title, end value and range text the view paints
  // lies whole inside its box and inside the view.
  void noPaintedTextIsCutInAllMetricsAt1280x800() {
    MainWindow w;
    open(w);
    ParallelCoordinatesView* view = w.explore()->view();
    const int last = static_cast<int>(view->axes().size()) - 1;
    for (int a : {0, last}) {
      const auto range = view->axisRange(a);
      QVERIFY(range);
      w.brushes()->set(view->axes()[static_cast<std::size_t>(a)], range->first, (range->first + range->second) / 2);
    }
    w.workspace()->showPanel(w.explore());
    QTest::qWait(30);
    QApplication::processEvents();
    QVERIFY(view->isVisible());
    QVERIFY(!view->brushText(last).isEmpty());
    const QStringList cut = cutPaintedText(view);
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join('\n')));
  }

  // The Pareto panel at both sizes with every legend entry a tuned study
  // has: each entry is painted whole in its cell, as are the chart's other
  // texts, and the premise banner is a summary of two lines at most, the
  // numbers in words, that unfolds its details on a click.
  void theParetoLegendAndThePremiseBannerFitAt1280x800And1920x1080() {
    StudyResult tuned = study_;
    ArchitectureResult& r = tuned.architectures[static_cast<std::size_t>(a_)];
    QVERIFY(r.objective);
    ArchitectureTuning t;
    t.labels = {"battery_heat_supply_C"};
    t.nominal = {35};
    t.tuned = {30};
    t.nominalObjective = *r.objective;
    t.tunedObjective = *r.objective * 0.9;
    t.evaluations = 5;
    t.stop = "budget spent";
    r.tuning = t;
    r.tunedPareto = true;
    tuned.tuning.ran = true;
    tuned.tuning.candidates = 1;
    if (!r.pareto) tuned.tuning.entered = {r.arch.id};
    const QStringList entries = {"architectures",      "Pareto front", "selected",   "compared",
                                 "multi-metric front", "tuned",        "tuned front"};
    for (const QSize size : {QSize(1280, 800), QSize(1920, 1080)}) {
      const QString at = QString("%1x%2: ").arg(size.width()).arg(size.height());
      MainWindow w;
      open(w, size.width(), size.height(), &tuned);
      w.workspace()->showPanel(w.paretoChart());
      QTest::qWait(30);
      QApplication::processEvents();
      ParetoChart* chart = w.paretoChart();
      QCOMPARE(chart->legendEntries(), entries);
      const PlotText text = plotText(chart->plot());
      QVERIFY2(text.cut.isEmpty(), qPrintable(at + text.cut.join('\n')));
      for (const QString& entry : entries)
        QVERIFY2(text.painted.contains(entry), qPrintable(at + entry + " not painted: " + text.painted.join('|')));
      // The legend stays under the plot, in two rows at most.
      QCPLegend* legend = chart->plot()->legend;
      QVERIFY2(legend->rowCount() <= 2, qPrintable(at + QString::number(legend->rowCount())));
      QVERIFY(legend->outerRect().top() >= chart->plot()->axisRect()->outerRect().bottom() - 1);

      PremiseBanner* banner = chart->premiseBanner();
      QVERIFY(!banner->isHidden());
      const int line = banner->fontMetrics().lineSpacing();
      QVERIFY2(
          banner->height() <= 2 * line + 16,
          qPrintable(at +
                     QString("banner %1 px, line %2 px: %3").arg(banner->height()).arg(line).arg(banner->summary())));
      QVERIFY(!banner->detailsShown());
      QVERIFY2(QRegularExpression("\\d+ of \\d+ targets met by all").match(banner->summary()).hasMatch(),
               qPrintable(banner->summary()));
      QVERIFY2(banner->summary().contains("Tuned 1: entered the front"), qPrintable(banner->summary()));
      const int folded = banner->height();
      QTest::mouseClick(banner->detailsButton(), Qt::LeftButton);
      QTRY_VERIFY(banner->detailsShown());
      QTRY_VERIFY(banner->height() > folded);
      QVERIFY(banner->details().contains("in its target at the end in"));
      QTest::mouseClick(banner->detailsButton(), Qt::LeftButton);
      QTRY_VERIFY(!banner->detailsShown());
    }
  }

  // Every panel in front in turn at 1280 x 800: no label or button is
  // narrower than its text, none reaches past the panel that holds it, and
  // every chart's axis titles fit along their axes.
  void noTextIsCutAt1280x800() {
    MainWindow w;
    open(w);
    ArchitectureTablePanel* panel = w.architectureTable();
    QTest::mouseClick(panel->table()->viewport(), Qt::LeftButton, Qt::NoModifier, tableCell(panel, a_));
    QTest::mouseClick(panel->table()->viewport(), Qt::LeftButton, Qt::ControlModifier, tableCell(panel, b_));
    QTRY_VERIFY(!w.comparison()->drawingPending());
    ResultsWorkspace* ws = w.workspace();
    QStringList cut;
    for (QDockWidget* dock : ws->docks()) {
      ws->showPanel(dock->widget());
      QTest::qWait(30);
      QApplication::processEvents();
      const QRect dockRect(dock->mapTo(&w, QPoint(0, 0)), dock->size());
      for (QWidget* child : dock->findChildren<QWidget*>()) {
        if (!child->isVisible() || child->width() <= 0) continue;
        // Inside a scroll area's viewport a widget may be scrolled out of view.
        bool scrolled = false;
        for (QWidget* p = child->parentWidget(); p && p != dock; p = p->parentWidget())
          scrolled |= qobject_cast<QAbstractScrollArea*>(p) != nullptr;
        QString text;
        int needed = 0;
        if (auto* label = qobject_cast<QLabel*>(child); label && !label->wordWrap() && !label->text().isEmpty()) {
          text = label->text();
          needed = label->sizeHint().width();
        } else if (auto* button = qobject_cast<QAbstractButton*>(child); button && !button->text().isEmpty()) {
          text = button->text();
          needed = button->sizeHint().width();
        }
        if (!text.isEmpty() && child->width() + 1 < needed)
          cut << QString("%1: \"%2\" %3 px wide, needs %4")
                     .arg(dock->objectName(), text)
                     .arg(child->width())
                     .arg(needed);
        if (!text.isEmpty() && !scrolled) {
          const QRect r(child->mapTo(&w, QPoint(0, 0)), child->size());
          if (!dockRect.adjusted(-1, -1, 1, 1).contains(r))
            cut << QString("%1: \"%2\" reaches past its panel").arg(dock->objectName(), text);
        }
        if (auto* plot = qobject_cast<QCustomPlot*>(child)) {
          for (QCPAxisRect* rect : plot->axisRects())
            for (QCPAxis* axis : rect->axes()) {
              if (!axis->visible() || axis->label().isEmpty()) continue;
              const QFontMetrics fm(axis->labelFont());
              const int length = fm.horizontalAdvance(axis->label());
              // The title is centred on its axis: it must fit the axis' length.
              const bool vertical = axis->orientation() == Qt::Vertical;
              const int room = vertical ? rect->height() + rect->margins().top() + rect->margins().bottom()
                                        : rect->width() + rect->margins().left() + rect->margins().right();
              if (length > room)
                cut << QString("%1: axis title \"%2\" %3 px along a %4 px chart")
                           .arg(dock->objectName(), axis->label())
                           .arg(length)
                           .arg(room);
              // Beside the axis there is room for the title's height.
              const QMargins m = rect->margins();
              const int side = axis->axisType() == QCPAxis::atLeft    ? m.left()
                               : axis->axisType() == QCPAxis::atRight ? m.right()
                               : axis->axisType() == QCPAxis::atTop   ? m.top()
                                                                      : m.bottom();
              if (side < fm.height() || !plot->rect().adjusted(-1, -1, 1, 1).contains(rect->outerRect()))
                cut << QString("%1: axis title \"%2\" has no room beside its axis")
                           .arg(dock->objectName(), axis->label());
            }
        }
      }
    }
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join('\n')));
  }
};

QTEST_MAIN(WorkspaceTest)
#include "test_ui_workspace.moc"
