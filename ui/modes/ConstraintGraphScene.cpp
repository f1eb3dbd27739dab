#include "ui/modes/ConstraintGraphScene.h"

#include <QGraphicsLineItem>
#include <QGraphicsSceneMouseEvent>
#include <QKeyEvent>
#include <QPen>
#include <QtMath>
#include <algorithm>

#include "core/model/ModeAnalysis.h"
#include "ui/modes/ComponentNodeItem.h"
#include "ui/modes/HeatTransferItem.h"
#include "ui/modes/KindColours.h"

namespace tmsarch::ui {
namespace {

bool edgesUsable(const Project& project, const Mode& mode) {
  if (mode.edges.empty()) return false;
  const int n = static_cast<int>(project.components.size());
  return std::all_of(mode.edges.begin(), mode.edges.end(), [n](const HeatTransfer& e) {
    return e.from >= 0 && e.to >= 0 && e.from < n && e.to < n && e.from != e.to;
  });
}

}  // namespace

ConstraintGraphScene::ConstraintGraphScene(QObject* parent) : QGraphicsScene(parent) {
  setSceneRect(-260, -230, 520, 460);
}

void ConstraintGraphScene::showMode(const Project& project, int modeIndex) {
  const std::vector<int> keepSelected = selectedHeatTransfers();
  clear();
  nodes_.clear();
  edges_.clear();
  dragFrom_ = nullptr;
  rubberBand_ = nullptr;
  const int n = static_cast<int>(project.components.size());
  const bool validMode = modeIndex >= 0 && modeIndex < static_cast<int>(project.modes.size());
  std::vector<int> groupOf(static_cast<std::size_t>(n), -1);
  if (validMode && edgesUsable(project, project.modes[modeIndex])) {
    std::vector<Diagnostic> ignored;  // shown by the editor's validation list
    const ModeAnalysis analysis = analyzeMode(project, modeIndex, &ignored);
    if (analysis.groupOf.size() == groupOf.size()) groupOf = analysis.groupOf;
  }
  // Components on a circle, in library order, starting at the top.
  const double radius = n > 1 ? std::min(190.0, 40.0 + 25.0 * n) : 0;
  for (int c = 0; c < n; ++c) {
    const double angle = -M_PI / 2 + 2 * M_PI * c / std::max(1, n);
    auto* node = new ComponentNodeItem(c, project.components[c], groupColour(groupOf[c]));
    node->setPos(radius * std::cos(angle), radius * std::sin(angle));
    addItem(node);
    nodes_.push_back(node);
  }
  if (!validMode) return;
  const Mode& mode = project.modes[modeIndex];
  for (int e = 0; e < static_cast<int>(mode.edges.size()); ++e) {
    const HeatTransfer& t = mode.edges[e];
    if (t.from < 0 || t.to < 0 || t.from >= n || t.to >= n || t.from == t.to) continue;
    const bool reverseExists = std::any_of(mode.edges.begin(), mode.edges.end(),
                                           [&](const HeatTransfer& o) { return o.from == t.to && o.to == t.from; });
    auto* item = new HeatTransferItem(e, nodes_[t.from]->pos(), nodes_[t.to]->pos(), ComponentNodeItem::kRadius,
                                      reverseExists, groupColour(groupOf[t.from]));
    addItem(item);
    edges_.push_back(item);
    if (std::find(keepSelected.begin(), keepSelected.end(), e) != keepSelected.end()) item->setSelected(true);
  }
}

QPointF ConstraintGraphScene::nodePosition(int component) const {
  if (component < 0 || component >= static_cast<int>(nodes_.size())) return {};
  return nodes_[component]->pos();
}

std::vector<int> ConstraintGraphScene::selectedHeatTransfers() const {
  std::vector<int> out;
  for (const auto* e : edges_)
    if (e->isSelected()) out.push_back(e->edge());
  std::sort(out.begin(), out.end());
  return out;
}

void ConstraintGraphScene::selectHeatTransfer(int edge) {
  for (auto* e : edges_) e->setSelected(e->edge() == edge);
}

ComponentNodeItem* ConstraintGraphScene::nodeAt(const QPointF& scenePos) const {
  for (auto* node : nodes_)
    if (QLineF(node->pos(), scenePos).length() <= ComponentNodeItem::kRadius) return node;
  return nullptr;
}

void ConstraintGraphScene::mousePressEvent(QGraphicsSceneMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    if (auto* node = nodeAt(event->scenePos())) {
      dragFrom_ = node;
      rubberBand_ = addLine(QLineF(node->pos(), event->scenePos()), QPen(Qt::darkGray, 2, Qt::DashLine));
      rubberBand_->setZValue(2);
      event->accept();
      return;
    }
  }
  QGraphicsScene::mousePressEvent(event);
}

void ConstraintGraphScene::mouseMoveEvent(QGraphicsSceneMouseEvent* event) {
  if (dragFrom_ && rubberBand_) {
    rubberBand_->setLine(QLineF(dragFrom_->pos(), event->scenePos()));
    event->accept();
    return;
  }
  QGraphicsScene::mouseMoveEvent(event);
}

void ConstraintGraphScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
  if (dragFrom_) {
    const int from = dragFrom_->component();
    ComponentNodeItem* target = nodeAt(event->scenePos());
    delete rubberBand_;
    rubberBand_ = nullptr;
    dragFrom_ = nullptr;
    event->accept();
    // A release on the start node is a click, not a self-loop (the validator
    // rejects those anyway).
    if (target && target->component() != from) emit heatTransferDrawn(from, target->component());
    return;
  }
  QGraphicsScene::mouseReleaseEvent(event);
}

void ConstraintGraphScene::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
    const auto selected = selectedHeatTransfers();
    if (!selected.empty()) emit deleteRequested(selected);
    event->accept();
    return;
  }
  QGraphicsScene::keyPressEvent(event);
}

}  // namespace tmsarch::ui
