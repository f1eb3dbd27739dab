#include "ui/results/ParallelCoordinatesView.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "ui/results/ChosenFront.h"
#include "ui/results/MetricBrushes.h"
#include "ui/results/MetricText.h"
#include "ui/study/StudyResults.h"

namespace tmsarch::ui {
namespace {

constexpr double kTitleHeight = 64;     // axis names, up to five lines
constexpr int kMinAxisSpacing_px = 76;  // a title of 10-12 characters a line
constexpr double kEndLabelHeight = 16;  // the largest value above an axis, the smallest below
constexpr double kBrushTextHeight = 34;
constexpr double kGrab_px = 14;  // how far from an axis a press still brushes it
constexpr double kClick_px = 3;  // a press that moves less is a click
constexpr double kBrushHalfWidth = 8;

const QColor kPareto(0x1a, 0x98, 0x50);
const QColor kPassing(0x45, 0x75, 0xb4, 150);
const QColor kFiltered(0x99, 0x99, 0x99, 45);
const QColor kCurrent(0xd7, 0x30, 0x27);
const QColor kNdFront(0xe6, 0x6b, 0x00);

}  // namespace

ParallelCoordinatesView::ParallelCoordinatesView(StudyResults* results, MetricBrushes* brushes,
                                                 ArchitectureSelection* selection, ChosenFront* front, QWidget* parent)
    : QWidget(parent), results_(results), brushes_(brushes), selection_(selection), front_(front), axes_(allMetrics()) {
  setMinimumSize(minimumSizeHint());
  setMouseTracking(false);
  setToolTip(
      tr("Drag up or down on an axis to keep the architectures in that range; drag a brush to move it; click the "
         "axis off the brush to clear it. Brushes on several axes must all hold."));
  auto again = [this] {
    recomputeRanges();
    update();
  };
  connect(results_, &StudyResults::reset, this, again);
  connect(results_, &StudyResults::architectureAdded, this, again);
  connect(brushes_, &MetricBrushes::changed, this, qOverload<>(&QWidget::update));
  connect(selection_, &ArchitectureSelection::currentChanged, this, qOverload<>(&QWidget::update));
  connect(front_, &ChosenFront::axesChanged, this, qOverload<>(&QWidget::update));
  recomputeRanges();
}

void ParallelCoordinatesView::recomputeRanges() {
  ranges_.assign(axes_.size(), std::nullopt);
  for (std::size_t a = 0; a < axes_.size(); ++a)
    for (int r = 0; r < results_->count(); ++r) {
      const std::optional<double> v = results_->metric(r, axes_[a]);
      if (!v) continue;
      auto& range = ranges_[a];
      range = range ? std::make_pair(std::min(range->first, *v), std::max(range->second, *v)) : std::make_pair(*v, *v);
    }
  // A single value gets a span of its own size (or 1 around zero), so that
  // it sits mid-axis.
  for (auto& range : ranges_)
    if (range && range->first == range->second) {
      const double pad = std::max(std::abs(range->first) * 0.1, 0.5);
      range = std::make_pair(range->first - pad, range->second + pad);
    }
}

QSize ParallelCoordinatesView::minimumSizeHint() const {
  return {static_cast<int>(axes_.size()) * kMinAxisSpacing_px, 260};
}

QSize ParallelCoordinatesView::sizeHint() const {
  return {static_cast<int>(axes_.size()) * (kMinAxisSpacing_px + 14), 320};
}

double ParallelCoordinatesView::plotTop() const {
  return kTitleHeight + kEndLabelHeight;
}

double ParallelCoordinatesView::plotBottom() const {
  return std::max(plotTop() + 20, height() - kEndLabelHeight - kBrushTextHeight);
}

double ParallelCoordinatesView::axisX(int axis) const {
  return (axis + 0.5) * width() / static_cast<double>(axes_.size());
}

std::optional<std::pair<double, double>> ParallelCoordinatesView::axisRange(int axis) const {
  if (axis < 0 || axis >= static_cast<int>(ranges_.size())) return std::nullopt;
  return ranges_[static_cast<std::size_t>(axis)];
}

std::optional<double> ParallelCoordinatesView::valueY(int axis, double value) const {
  const auto range = axisRange(axis);
  if (!range) return std::nullopt;
  const double t = (value - range->first) / (range->second - range->first);
  return plotBottom() - t * (plotBottom() - plotTop());
}

std::optional<double> ParallelCoordinatesView::valueAt(int axis, double y) const {
  const auto range = axisRange(axis);
  if (!range) return std::nullopt;
  const double t = (plotBottom() - std::clamp(y, plotTop(), plotBottom())) / (plotBottom() - plotTop());
  return range->first + t * (range->second - range->first);
}

QString ParallelCoordinatesView::brushText(int axis) const {
  if (axis < 0 || axis >= static_cast<int>(axes_.size())) return {};
  const auto r = brushes_->range(axes_[static_cast<std::size_t>(axis)]);
  return r ? MetricBrushes::rangeText(*r) : QString();
}

QString ParallelCoordinatesView::axisTitle(int axis) const {
  if (axis < 0 || axis >= static_cast<int>(axes_.size())) return {};
  const StudyMetric m = axes_[static_cast<std::size_t>(axis)];
  // Most metrics are better low; the exceptions say so where they are read.
  switch (metricSense(m)) {
    case MetricSense::Maximise: return tr("%1, higher is better").arg(metricNameWithUnit(m));
    case MetricSense::Describe: return tr("%1, no better direction").arg(metricNameWithUnit(m));
    case MetricSense::Minimise: break;
  }
  return metricNameWithUnit(m);
}

int ParallelCoordinatesView::axisNear(double x) const {
  for (int a = 0; a < static_cast<int>(axes_.size()); ++a)
    if (std::abs(x - axisX(a)) <= kGrab_px) return a;
  return -1;
}

void ParallelCoordinatesView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const int n = static_cast<int>(axes_.size());
  const double spacing = width() / static_cast<double>(n);
  QFont small = font();
  small.setPointSizeF(std::max(6.0, font().pointSizeF() - 1));

  // Polylines: the faint ones first, then those that pass, the Pareto ones
  // and the current architecture on top.
  auto polyline = [&](int row) {
    QPainterPath path;
    bool open = false;
    for (int a = 0; a < n; ++a) {
      const std::optional<double> v = results_->metric(row, axes_[static_cast<std::size_t>(a)]);
      const std::optional<double> y = v ? valueY(a, *v) : std::nullopt;
      if (!y) {
        open = false;  // no value on this axis: the line breaks
        continue;
      }
      if (open)
        path.lineTo(axisX(a), *y);
      else
        path.moveTo(axisX(a), *y);
      open = true;
    }
    return path;
  };
  std::vector<int> faint, passing, pareto;
  for (int r = 0; r < results_->count(); ++r) {
    if (!brushes_->passes(r))
      faint.push_back(r);
    else if (results_->at(r)->pareto)
      pareto.push_back(r);
    else
      passing.push_back(r);
  }
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(kFiltered, 1));
  for (int r : faint) p.drawPath(polyline(r));
  p.setPen(QPen(kPassing, 1.2));
  for (int r : passing) p.drawPath(polyline(r));
  p.setPen(QPen(kPareto, 2));
  for (int r : pareto) p.drawPath(polyline(r));
  // Members of the front over the metrics chosen in the Pareto chart,
  // dashed over whatever colour they have, so that they show among the rest.
  QPen dashed(kNdFront, 1.6, Qt::DashLine);
  p.setPen(dashed);
  for (int r : ndFrontRows())
    if (brushes_->passes(r)) p.drawPath(polyline(r));
  if (results_->at(selection_->current())) {
    p.setPen(QPen(kCurrent, 2.5));
    p.drawPath(polyline(selection_->current()));
  }

  // Axes with their names, end values and brushes.
  for (int a = 0; a < n; ++a) {
    const StudyMetric m = axes_[static_cast<std::size_t>(a)];
    const double x = axisX(a);
    p.setPen(QPen(palette().text().color(), 1));
    p.drawLine(QPointF(x, plotTop()), QPointF(x, plotBottom()));
    p.setFont(small);
    p.drawText(QRectF(x - spacing / 2 + 2, 2, spacing - 4, kTitleHeight - 2),
               Qt::AlignHCenter | Qt::AlignBottom | Qt::TextWordWrap, axisTitle(a));
    if (const auto range = axisRange(a)) {
      p.drawText(QRectF(x - spacing / 2, kTitleHeight, spacing, kEndLabelHeight), Qt::AlignCenter,
                 metricNumber(range->second));
      p.drawText(QRectF(x - spacing / 2, plotBottom(), spacing, kEndLabelHeight), Qt::AlignCenter,
                 metricNumber(range->first));
    }
    const auto brush = brushes_->range(m);
    if (!brush) continue;
    const auto yHi = valueY(a, brush->max), yLo = valueY(a, brush->min);
    if (yHi && yLo) {
      const double top = std::clamp(*yHi, plotTop(), plotBottom()), bottom = std::clamp(*yLo, plotTop(), plotBottom());
      p.setPen(QPen(QColor(0x20, 0x20, 0x20), 1));
      p.setBrush(QColor(0xfd, 0xae, 0x61, 150));
      p.drawRect(QRectF(x - kBrushHalfWidth, top, 2 * kBrushHalfWidth, std::max(2.0, bottom - top)));
      p.setBrush(Qt::NoBrush);
    }
    QFont bold = small;
    bold.setBold(true);
    p.setFont(bold);
    p.setPen(palette().text().color());
    p.drawText(QRectF(x - spacing / 2 + 2, plotBottom() + kEndLabelHeight, spacing - 4, kBrushTextHeight),
               Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap, MetricBrushes::rangeText(*brush));
  }
  if (results_->count() == 0) {
    p.setFont(font());
    p.setPen(palette().placeholderText().color());
    p.drawText(rect(), Qt::AlignCenter, tr("Run a study to explore its metrics."));
  }
}

void ParallelCoordinatesView::mousePressEvent(QMouseEvent* event) {
  drag_ = Drag::None;
  if (event->button() != Qt::LeftButton) return;
  const QPointF at = event->position();
  const int axis = axisNear(at.x());
  if (axis < 0 || !axisRange(axis) || at.y() < plotTop() - kGrab_px || at.y() > plotBottom() + kGrab_px) return;
  dragAxis_ = axis;
  pressY_ = at.y();
  moved_ = 0;
  drag_ = Drag::Create;
  if (const auto brush = brushes_->range(axes_[static_cast<std::size_t>(axis)])) {
    const double top = *valueY(axis, brush->max), bottom = *valueY(axis, brush->min);
    if (at.y() >= std::min(top, bottom) - 2 && at.y() <= std::max(top, bottom) + 2) {
      drag_ = Drag::Move;
      moveMin_ = brush->min;
      moveMax_ = brush->max;
    }
  }
}

void ParallelCoordinatesView::mouseMoveEvent(QMouseEvent* event) {
  if (drag_ == Drag::None) return;
  const double y = event->position().y();
  moved_ = std::max(moved_, std::abs(y - pressY_));
  if (moved_ < kClick_px) return;
  const StudyMetric m = axes_[static_cast<std::size_t>(dragAxis_)];
  if (drag_ == Drag::Create) {
    brushes_->set(m, *valueAt(dragAxis_, pressY_), *valueAt(dragAxis_, y));
    return;
  }
  // The value under the pointer moves by as much as the pointer, unclamped,
  // so that a brush can be pushed against the end of its axis.
  const auto range = *axisRange(dragAxis_);
  const double perPixel = (range.second - range.first) / (plotBottom() - plotTop());
  const double shift = (pressY_ - y) * perPixel;
  brushes_->set(m, moveMin_ + shift, moveMax_ + shift);
}

void ParallelCoordinatesView::mouseReleaseEvent(QMouseEvent* event) {
  if (drag_ == Drag::None || event->button() != Qt::LeftButton) return;
  mouseMoveEvent(event);
  // A click off the brush clears it; one on the brush leaves it.
  if (moved_ < kClick_px && drag_ == Drag::Create) brushes_->clear(axes_[static_cast<std::size_t>(dragAxis_)]);
  drag_ = Drag::None;
  emit brushEdited();
}

std::vector<int> ParallelCoordinatesView::ndFrontRows() const {
  return front_->memberRows();
}

}  // namespace tmsarch::ui
