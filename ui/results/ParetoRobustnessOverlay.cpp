#include "ui/results/ParetoRobustnessOverlay.h"

#include <qcustomplot.h>
#include <algorithm>
#include <cmath>

namespace tmsarch::ui {
namespace {

const QColor kRobust(0x7b, 0x32, 0x94);  // apart from the blue points and the green front

}  // namespace

void ParetoRobustnessOverlay::show(const std::vector<Mark>& marks) {
  clear();
  for (const Mark& m : marks) {
    auto* bar = new QCPItemLine(plot_);
    bar->start->setCoords(m.x, m.p5);
    bar->end->setCoords(m.x, m.p95);
    bar->setHead(QCPLineEnding(QCPLineEnding::esBar, 6));
    bar->setTail(QCPLineEnding(QCPLineEnding::esBar, 6));
    QColor line = kRobust;
    line.setAlpha(160);
    bar->setPen(QPen(line, 1));
    auto* disc = new QCPItemTracer(plot_);
    disc->setStyle(QCPItemTracer::tsCircle);
    disc->setSize(11);
    disc->position->setCoords(m.x, m.y);
    QColor fill = kRobust;
    fill.setAlpha(static_cast<int>(std::lround(255 * std::clamp(m.probability, 0.0, 1.0))));
    disc->setBrush(fill);
    disc->setPen(Qt::NoPen);
    drawn_.push_back({m.row, bar, disc});
  }
}

void ParetoRobustnessOverlay::clear() {
  for (const Drawn& d : drawn_) {
    plot_->removeItem(d.bar);
    plot_->removeItem(d.disc);
  }
  drawn_.clear();
}

std::optional<std::pair<double, double>> ParetoRobustnessOverlay::barRange(int row) const {
  for (const Drawn& d : drawn_)
    if (d.row == row) return std::make_pair(d.bar->start->coords().y(), d.bar->end->coords().y());
  return std::nullopt;
}

std::optional<int> ParetoRobustnessOverlay::discAlpha(int row) const {
  for (const Drawn& d : drawn_)
    if (d.row == row) return d.disc->brush().color().alpha();
  return std::nullopt;
}

}  // namespace tmsarch::ui
