#pragma once

#include <QGraphicsScene>
#include <QPointF>
#include <vector>

#include "core/model/Project.h"

class QGraphicsLineItem;

namespace tmsarch::ui {

class ComponentNodeItem;
class HeatTransferItem;

// The constraint graph of one mode (docs/method.md#modes-and-groups) drawn for editing: components
// as nodes on a circle, heat transfers as arrows coloured by coolant group.
// Dragging from one component to another asks for a new heat transfer;
// Delete asks to remove the selected ones. The scene never edits the project
// itself: the mode editor turns the requests into undoable edits.
class ConstraintGraphScene : public QGraphicsScene {
  Q_OBJECT
 public:
  explicit ConstraintGraphScene(QObject* parent = nullptr);

  // Redraws `project.modes[modeIndex]`; an invalid index shows the nodes only.
  void showMode(const Project& project, int modeIndex);

  QPointF nodePosition(int component) const;
  std::vector<int> selectedHeatTransfers() const;  // edge indices, ascending
  void selectHeatTransfer(int edge);
  int heatTransferCount() const { return static_cast<int>(edges_.size()); }

 signals:
  void heatTransferDrawn(int fromComponent, int toComponent);
  void deleteRequested(const std::vector<int>& edges);

 protected:
  void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
  void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
  void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  ComponentNodeItem* nodeAt(const QPointF& scenePos) const;

  std::vector<ComponentNodeItem*> nodes_;
  std::vector<HeatTransferItem*> edges_;
  ComponentNodeItem* dragFrom_ = nullptr;
  QGraphicsLineItem* rubberBand_ = nullptr;
};

}  // namespace tmsarch::ui
