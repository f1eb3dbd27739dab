#include "ui/results/ParetoChart.h"

#include <qcustomplot.h>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/results/ChosenFront.h"
#include "ui/results/MetricText.h"
#include "ui/results/PremiseBanner.h"
#include "ui/study/StudyResults.h"

namespace tmsarch::ui {
namespace {

enum GraphIndex { kAll = 0, kFront = 1, kSelected = 2, kCompared = 3, kNdFront = 4, kTuned = 5, kTunedFront = 6 };
const QColor kTunedColour(0xc5, 0x1b, 0x7d);
constexpr double kPickRadius_px = 10;
constexpr double kMargin = 0.08;  // of the data span, on each side of each axis

QComboBox* metricCombo(const QString& tip) {
  auto* combo = new QComboBox;
  for (StudyMetric m : paretoMetrics()) combo->addItem(metricNameWithUnit(m), static_cast<int>(m));
  combo->setToolTip(tip);
  return combo;
}

// Where the best architectures sit for the senses of the two axes.
QString betterSentence(StudyMetric x, StudyMetric y) {
  const bool xHigh = metricSense(x) == MetricSense::Maximise, yHigh = metricSense(y) == MetricSense::Maximise;
  const QString corner = QStringLiteral("%1 %2").arg(yHigh ? ParetoChart::tr("top") : ParetoChart::tr("bottom"),
                                                     xHigh ? ParetoChart::tr("right") : ParetoChart::tr("left"));
  if (xHigh == yHigh)
    return (xHigh ? ParetoChart::tr("Higher is better on both axes: the best architectures are %1")
                  : ParetoChart::tr("Lower is better on both axes: the best architectures are %1"))
        .arg(corner);
  return (xHigh ? ParetoChart::tr("Higher is better on x, lower on y: the best architectures are %1")
                : ParetoChart::tr("Lower is better on x, higher on y: the best architectures are %1"))
      .arg(corner);
}

// What tuning did to an architecture, for its hover text.
QString tunedText(const ArchitectureResult& r) {
  if (!r.tuning || !r.tuning->error.empty()) return {};
  const ArchitectureTuning& t = *r.tuning;
  QString text = ParetoChart::tr("; tuned objective %1 (nominal %2, gain %3)")
                     .arg(t.tunedObjective, 0, 'g', 4)
                     .arg(t.nominalObjective, 0, 'g', 4)
                     .arg(t.nominalObjective - t.tunedObjective, 0, 'g', 3);
  if (r.tunedPareto && !r.pareto) text += ParetoChart::tr(", entered the front by tuning");
  if (!r.tunedPareto && r.pareto) text += ParetoChart::tr(", left the front after tuning");
  return text;
}

}  // namespace

ParetoChart::ParetoChart(StudyResults* results, ArchitectureSelection* selection, ChosenFront* chosenFront,
                         QWidget* parent)
    : QWidget(parent),
      results_(results),
      selection_(selection),
      xChoice_(metricCombo(tr("Metric on the horizontal axis"))),
      yChoice_(metricCombo(tr("Metric on the vertical axis"))),
      plot_(new QCustomPlot),
      hover_(new QLabel),
      fit_(new QPushButton(tr("&Fit"))),
      premise_(new PremiseBanner(results)),
      frontAxesButton_(new QPushButton),
      chosenFront_(chosenFront),
      robust_(plot_) {
  fit_->setToolTip(tr("Show every point again after zooming (wheel) or panning (drag)"));
  auto* axes = new QHBoxLayout;
  auto* xLabel = new QLabel(tr("&x:"));
  xLabel->setBuddy(xChoice_);
  auto* yLabel = new QLabel(tr("&y:"));
  yLabel->setBuddy(yChoice_);
  axes->addWidget(xLabel);
  axes->addWidget(xChoice_, 1);
  axes->addWidget(yLabel);
  axes->addWidget(yChoice_, 1);
  axes->addWidget(fit_);
  axes->addWidget(frontAxesButton_);
  // The metrics of the N-metric front, checked in a menu; the chart marks its
  // members on whichever two axes it shows.
  auto* menu = new QMenu(frontAxesButton_);
  for (StudyMetric m : paretoMetrics()) {
    QAction* action = menu->addAction(metricNameWithUnit(m));
    action->setCheckable(true);
    action->setData(static_cast<int>(m));
    connect(action, &QAction::toggled, this, [this, menu] {
      std::vector<StudyMetric> checked;
      for (QAction* a : menu->actions())
        if (a->isChecked()) checked.push_back(static_cast<StudyMetric>(a->data().toInt()));
      chosenFront_->setAxes(std::move(checked));
    });
  }
  frontAxesButton_->setMenu(menu);
  frontAxesButton_->setToolTip(
      tr("The front over several metrics at once: an architecture no other beats on all of them; its members are "
         "ringed on whichever two axes the chart shows"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(premise_);
  layout->addLayout(axes);
  layout->addWidget(plot_, 1);
  layout->addWidget(hover_);
  plot_->setMinimumSize(240, 160);
  plot_->setMouseTracking(true);
  plot_->setToolTip(
      tr("Hover a point to see the architecture; click it to select it, Ctrl+click a second one to compare the "
         "two; wheel zooms, drag pans"));
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);

  auto* all = plot_->addGraph();
  all->setLineStyle(QCPGraph::lsNone);
  all->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssCircle, QColor(0x45, 0x75, 0xb4), QColor(0x45, 0x75, 0xb4, 90), 7));
  all->setName(tr("architectures"));
  auto* front = plot_->addGraph();
  front->setLineStyle(QCPGraph::lsStepLeft);
  front->setPen(QPen(QColor(0x1a, 0x98, 0x50), 1.5));
  front->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(0x1a, 0x98, 0x50), QColor(0x1a, 0x98, 0x50), 9));
  front->setName(tr("Pareto front"));
  auto* selected = plot_->addGraph();
  selected->setLineStyle(QCPGraph::lsNone);
  selected->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(0xd7, 0x30, 0x27), 2.5), Qt::NoBrush, 16));
  selected->setName(tr("selected"));
  auto* compared = plot_->addGraph();
  compared->setLineStyle(QCPGraph::lsNone);
  compared->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssSquare, QPen(QColor(0x75, 0x3f, 0xa8), 2.5), Qt::NoBrush, 15));
  compared->setName(tr("compared"));
  auto* nd = plot_->addGraph();
  nd->setLineStyle(QCPGraph::lsNone);
  nd->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssDiamond, QPen(QColor(0xe6, 0x6b, 0x00), 1.8), Qt::NoBrush, 13));
  nd->setName(tr("multi-metric front"));
  auto* tuned = plot_->addGraph();
  tuned->setLineStyle(QCPGraph::lsNone);
  tuned->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, QPen(kTunedColour, 1.8), Qt::NoBrush, 10));
  tuned->setName(tr("tuned"));
  auto* tunedFront = plot_->addGraph();
  tunedFront->setLineStyle(QCPGraph::lsStepLeft);
  tunedFront->setPen(QPen(kTunedColour, 1.5, Qt::DashLine));
  tunedFront->setName(tr("tuned front"));
  // The legend in rows of their own under the plot, so it never hides a
  // point, with as many entries per row as fit (fitLegend): squeezed into
  // one row at 1280 x 800, QCustomPlot cuts each entry's text.
  plot_->legend->setVisible(true);
  plot_->axisRect()->insetLayout()->take(plot_->legend);
  plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  plot_->legend->setBorderPen(Qt::NoPen);
  plot_->plotLayout()->addElement(1, 0, plot_->legend);
  plot_->plotLayout()->setRowStretchFactor(1, 0.001);
  // Which way is better on the two axes, above the data, where the eye starts.
  plot_->plotLayout()->insertRow(0);
  better_ = new QCPTextElement(plot_, betterSentence(StudyMetric::ComplexityFactor, StudyMetric::Objective),
                               QFont(font().family(), 8));
  better_->setTextColor(QColor(0x44, 0x44, 0x44));
  plot_->plotLayout()->addElement(0, 0, better_);
  plot_->plotLayout()->setRowStretchFactor(0, 0.001);
  connect(fit_, &QPushButton::clicked, this, [this] {
    fitToData();
    plot_->replot();
  });

  xChoice_->setCurrentIndex(xChoice_->findData(static_cast<int>(StudyMetric::ComplexityFactor)));
  yChoice_->setCurrentIndex(yChoice_->findData(static_cast<int>(StudyMetric::Objective)));
  connect(xChoice_, &QComboBox::currentIndexChanged, this, [this] { rebuild(); });
  connect(yChoice_, &QComboBox::currentIndexChanged, this, [this] { rebuild(); });
  connect(chosenFront_, &ChosenFront::axesChanged, this, [this] {
    showFrontAxes();
    rebuild();
  });
  showFrontAxes();
  plot_->installEventFilter(this);
  connect(plot_, &QCustomPlot::mouseMove, this, &ParetoChart::mouseMoved);
  connect(plot_, &QCustomPlot::mousePress, this, &ParetoChart::mousePressed);
  connect(results_, &StudyResults::reset, this, &ParetoChart::rebuild);
  connect(results_, &StudyResults::architectureAdded, this, &ParetoChart::rebuild);
  connect(selection_, &ArchitectureSelection::currentChanged, this, &ParetoChart::highlight);
  connect(selection_, &ArchitectureSelection::compareChanged, this, [this] { highlight(selection_->current()); });
  rebuild();
}

void ParetoChart::setAxes(StudyMetric x, StudyMetric y) {
  const QSignalBlocker bx(xChoice_), by(yChoice_);
  xChoice_->setCurrentIndex(xChoice_->findData(static_cast<int>(x)));
  yChoice_->setCurrentIndex(yChoice_->findData(static_cast<int>(y)));
  rebuild();
}

void ParetoChart::setFrontAxes(std::vector<StudyMetric> axes) {
  chosenFront_->setAxes(std::move(axes));
}

const std::vector<StudyMetric>& ParetoChart::frontAxes() const {
  return chosenFront_->axes();
}

// The menu's checks and the button's text say which metrics the front is over.
void ParetoChart::showFrontAxes() {
  const std::vector<StudyMetric>& axes = chosenFront_->axes();
  for (QAction* a : frontAxesButton_->menu()->actions()) {
    const QSignalBlocker block(a);
    const auto m = static_cast<StudyMetric>(a->data().toInt());
    a->setChecked(std::find(axes.begin(), axes.end(), m) != axes.end());
  }
  frontAxesButton_->setText(tr("Front over %n metric(s)", nullptr, static_cast<int>(axes.size())));
}

std::vector<int> ParetoChart::ndFrontRows() const {
  std::vector<int> rows;
  for (const Point& p : points_)
    if (p.ndFront) rows.push_back(p.row);
  return rows;
}

void ParetoChart::setShownRows(std::function<bool(int)> shown) {
  shown_ = std::move(shown);
  rebuild();
}

void ParetoChart::rebuild() {
  const auto mx = static_cast<StudyMetric>(xChoice_->currentData().toInt());
  const auto my = static_cast<StudyMetric>(yChoice_->currentData().toInt());
  const std::vector<bool> front = paretoFrontOver(results_->project(), results_->architectures(), mx, my);
  points_.clear();
  for (int r = 0; r < results_->count(); ++r) {
    const auto x = results_->metric(r, mx), y = results_->metric(r, my);
    const auto i = static_cast<std::size_t>(r);
    if (x && y && (!shown_ || shown_(r)))
      points_.push_back({r, *x, *y, i < front.size() && front[i], chosenFront_->isMember(r)});
  }
  QVector<double> ax, ay, fx, fy;
  std::vector<Point> frontPoints;
  for (const Point& p : points_) {
    ax << p.x;
    ay << p.y;
    if (p.front) frontPoints.push_back(p);
  }
  std::sort(frontPoints.begin(), frontPoints.end(),
            [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  for (const Point& p : frontPoints) {
    fx << p.x;
    fy << p.y;
  }
  plot_->graph(kAll)->setData(ax, ay, true);
  plot_->graph(kFront)->setData(fx, fy, true);
  QVector<double> nx, ny;
  for (const Point& p : points_)
    if (p.ndFront) {
      nx << p.x;
      ny << p.y;
    }
  plot_->graph(kNdFront)->setData(nx, ny, true);
  std::vector<ParetoRobustnessOverlay::Mark> marks;
  if (my == StudyMetric::Objective)
    for (const Point& p : points_)
      if (const ArchitectureResult* r = results_->at(p.row); r && r->robustness && r->robustness->p5)
        marks.push_back({p.row, p.x, p.y, *r->robustness->p5, *r->robustness->p95, r->robustness->probability});
  robust_.show(marks);
  showTuning(my == StudyMetric::Objective && mx != StudyMetric::Objective, mx == StudyMetric::ComplexityFactor);
  plot_->xAxis->setLabel(metricNameWithUnit(mx));
  plot_->yAxis->setLabel(metricNameWithUnit(my));
  better_->setText(betterSentence(mx, my));
  fitToData();
  if (!points_.empty())
    hover_->setText(tr("%1 architecture(s), %2 on the front: hover a point to name it, click to select it, "
                       "Ctrl+click to compare")
                        .arg(points_.size())
                        .arg(frontPoints.size()));
  else
    hover_->setText(results_->count() ? tr("No architecture has both metrics yet (the objective is known when the "
                                           "study finishes).")
                                      : tr("Run a study to see the trade-off."));
  highlight(selection_->current());
}

void ParetoChart::fitToData() {
  if (points_.empty()) {
    plot_->xAxis->setRange(0, 1);
    plot_->yAxis->setRange(0, 1);
    return;
  }
  auto fit = [](QCPAxis* axis, double lo, double hi) {
    // A margin so that points on the border stay visible and clickable; a
    // single value gets a margin of its own size (or 1 around zero).
    const double span = hi - lo;
    const double pad = span > 0 ? span * kMargin : std::max(std::abs(lo) * kMargin, 0.5);
    axis->setRange(lo - pad, hi + pad);
  };
  auto [xLo, xHi] =
      std::minmax_element(points_.begin(), points_.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
  auto [yLo, yHi] =
      std::minmax_element(points_.begin(), points_.end(), [](const Point& a, const Point& b) { return a.y < b.y; });
  fit(plot_->xAxis, xLo->x, xHi->x);
  // The robust front's bars and the tuned points are data too: the axis
  // holds them whole.
  double lo = yLo->y, hi = yHi->y;
  for (const TunedPoint& t : tuned_) {
    lo = std::min(lo, t.y);
    hi = std::max(hi, t.y);
  }
  for (const Point& p : points_)
    if (const auto bar = robust_.barRange(p.row)) {
      lo = std::min(lo, bar->first);
      hi = std::max(hi, bar->second);
    }
  fit(plot_->yAxis, lo, hi);
}

void ParetoChart::highlight(int row) {
  highlighted_ = row;
  QVector<double> sx, sy;
  for (const Point& p : points_)
    if (p.row == row) {
      sx << p.x;
      sy << p.y;
    }
  plot_->graph(kSelected)->setData(sx, sy, true);
  QVector<double> cx, cy;
  for (const Point& p : points_)
    if (p.row == selection_->compare()) {
      cx << p.x;
      cy << p.y;
    }
  plot_->graph(kCompared)->setData(cx, cy, true);
  plot_->replot();
}

std::optional<QPointF> ParetoChart::pointPixel(int row) const {
  for (const Point& p : points_)
    if (p.row == row) {
      const QPointF inPlot(plot_->xAxis->coordToPixel(p.x), plot_->yAxis->coordToPixel(p.y));
      return inPlot;
    }
  return std::nullopt;
}

std::vector<int> ParetoChart::plottedRows() const {
  std::vector<int> rows;
  for (const Point& p : points_) rows.push_back(p.row);
  return rows;
}

std::vector<int> ParetoChart::frontRows() const {
  std::vector<int> rows;
  for (const Point& p : points_)
    if (p.front) rows.push_back(p.row);
  return rows;
}

QString ParetoChart::hoverText() const {
  return hover_->text();
}

QString ParetoChart::betterText() const {
  return better_->text();
}

int ParetoChart::rowNear(const QPointF& pixel) const {
  int best = -1;
  double bestDistance = kPickRadius_px;
  // Front points first among equals: several architectures can share a point.
  for (const Point& p : points_) {
    const QPointF at(plot_->xAxis->coordToPixel(p.x), plot_->yAxis->coordToPixel(p.y));
    const double d = QLineF(at, pixel).length() - (p.front ? 0.5 : 0);
    if (d < bestDistance) {
      bestDistance = d;
      best = p.row;
    }
  }
  for (const TunedPoint& t : tuned_) {
    const QPointF at(plot_->xAxis->coordToPixel(t.x), plot_->yAxis->coordToPixel(t.y));
    if (const double d = QLineF(at, pixel).length(); d < bestDistance) {
      bestDistance = d;
      best = t.row;
    }
  }
  return best;
}

void ParetoChart::mouseMoved(QMouseEvent* event) {
  const int row = rowNear(event->position());
  const ArchitectureResult* r = results_->at(row);
  if (!r) {
    QToolTip::hideText();
    return;
  }
  const auto mx = static_cast<StudyMetric>(xChoice_->currentData().toInt());
  const auto my = static_cast<StudyMetric>(yChoice_->currentData().toInt());
  const QString text = tr("%1: %2 = %3, %4 = %5%6")
                           .arg(QString::fromStdString(r->arch.id), xChoice_->currentText())
                           .arg(results_->metric(row, mx).value_or(0), 0, 'g', 4)
                           .arg(yChoice_->currentText())
                           .arg(results_->metric(row, my).value_or(0), 0, 'g', 4)
                           .arg(r->pareto ? tr(" (Pareto)") : QString()) +
                       (r->robustness ? tr(", P(Pareto) = %1").arg(r->robustness->probability, 0, 'f', 2) : QString()) +
                       tunedText(*r);
  hover_->setText(text);
  QToolTip::showText(plot_->mapToGlobal(event->position().toPoint()), text, plot_);
}

void ParetoChart::mousePressed(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  const int row = rowNear(event->position());
  if (row < 0) return;
  // Ctrl+click compares the point with the current architecture (again:
  // stops comparing); a plain click makes it current.
  if ((event->modifiers() & Qt::ControlModifier) && selection_->current() >= 0 && row != selection_->current())
    selection_->setCompare(row == selection_->compare() ? -1 : row);
  else
    selection_->setCurrent(row);
}

// The tuned objective of each tuned architecture beside its nominal point,
// joined to it by a line, and the front they make with every other
// architecture at its nominal objective (StudyResult's tunedPareto).
void ParetoChart::showTuning(bool objectiveAxis, bool overComplexity) {
  for (QCPItemLine* link : tunedLinks_) plot_->removeItem(link);
  tunedLinks_.clear();
  tuned_.clear();
  if (objectiveAxis)
    for (const Point& p : points_)
      if (const ArchitectureResult* r = results_->at(p.row); r && r->tuning && r->tuning->error.empty())
        tuned_.push_back({p.row, p.x, r->tuning->tunedObjective, r->tunedPareto});
  QVector<double> tx, ty;
  for (const TunedPoint& t : tuned_) {
    tx << t.x;
    ty << t.y;
    const auto nominal = std::find_if(points_.begin(), points_.end(), [&](const Point& p) { return p.row == t.row; });
    auto* link = new QCPItemLine(plot_);
    link->setPen(QPen(kTunedColour, 1));
    link->start->setCoords(nominal->x, nominal->y);
    link->end->setCoords(t.x, t.y);
    link->setSelectable(false);
    tunedLinks_.push_back(link);
  }
  plot_->graph(kTuned)->setData(tx, ty, true);
  // The tuned front as the nominal one is drawn: its members by complexity.
  std::vector<std::pair<double, double>> front;
  if (objectiveAxis && overComplexity && !tuned_.empty())
    for (const Point& p : points_)
      if (const ArchitectureResult* r = results_->at(p.row); r && r->tunedPareto) {
        const auto t = std::find_if(tuned_.begin(), tuned_.end(), [&](const TunedPoint& q) { return q.row == p.row; });
        front.emplace_back(p.x, t != tuned_.end() ? t->y : p.y);
      }
  std::sort(front.begin(), front.end());
  QVector<double> fx, fy;
  for (const auto& [x, y] : front) {
    fx << x;
    fy << y;
  }
  plot_->graph(kTunedFront)->setData(fx, fy, true);
  // Their legend entries only in a tuned study.
  for (int g : {kTuned, kTunedFront}) {
    plot_->graph(g)->removeFromLegend();
    if (!tuned_.empty() && (g == kTuned || !front.empty())) plot_->graph(g)->addToLegend();
  }
  fitLegend();
}

std::vector<int> ParetoChart::tunedRows() const {
  std::vector<int> rows;
  for (const TunedPoint& t : tuned_) rows.push_back(t.row);
  return rows;
}

std::optional<QPointF> ParetoChart::tunedPointPixel(int row) const {
  for (const TunedPoint& t : tuned_)
    if (t.row == row) return QPointF(plot_->xAxis->coordToPixel(t.x), plot_->yAxis->coordToPixel(t.y));
  return std::nullopt;
}

std::optional<double> ParetoChart::tunedValue(int row) const {
  for (const TunedPoint& t : tuned_)
    if (t.row == row) return t.y;
  return std::nullopt;
}

std::vector<int> ParetoChart::tunedFrontRows() const {
  std::vector<int> rows;
  if (plot_->graph(kTunedFront)->dataCount() == 0) return rows;
  for (const Point& p : points_)
    if (const ArchitectureResult* r = results_->at(p.row); r && r->tunedPareto) rows.push_back(p.row);
  return rows;
}

QStringList ParetoChart::legendEntries() const {
  QStringList names;
  for (int i = 0; i < plot_->legend->itemCount(); ++i)
    if (auto* item = qobject_cast<QCPPlottableLegendItem*>(plot_->legend->item(i))) names << item->plottable()->name();
  return names;
}

void ParetoChart::fitLegend() {
  QCPLegend* legend = plot_->legend;
  // The grid's cells, the empty ones of a last row that is not full too.
  std::vector<int> widths;
  for (int i = 0; i < legend->itemCount(); ++i)
    if (QCPAbstractLegendItem* item = legend->item(i)) widths.push_back(item->minimumOuterSizeHint().width());
  const int n = static_cast<int>(widths.size());
  if (n == 0) return;
  const QMargins outer = plot_->plotLayout()->margins(), inner = legend->margins();
  const int room = plot_->width() - outer.left() - outer.right() - inner.left() - inner.right();
  // The most columns whose widest entries fit side by side; entry i sits in
  // column i % columns when the legend fills columns first.
  int columns = 1;
  for (int k = n; k > 1 && columns == 1; --k) {
    int total = (k - 1) * legend->columnSpacing();
    for (int c = 0; c < k; ++c) {
      int widest = 0;
      for (int i = c; i < n; i += k) widest = std::max(widest, widths[static_cast<std::size_t>(i)]);
      total += widest;
    }
    if (total <= room) columns = k;
  }
  legend->setWrap(columns);
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
}

bool ParetoChart::eventFilter(QObject* watched, QEvent* event) {
  // Before the plot lays itself out at its new size.
  if (watched == plot_ && event->type() == QEvent::Resize) fitLegend();
  return QWidget::eventFilter(watched, event);
}

}  // namespace tmsarch::ui
