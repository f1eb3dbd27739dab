#pragma once

#include <QGraphicsRectItem>
#include <functional>

namespace tmsarch::ui {

// A node of the architecture drawing: the component's box (or a junction's
// clickable square around its dot) that carries the node's label and pump
// marks as children, so that they move with it. When the drawing lets the
// user place nodes it is movable, and reports every move so that the lines
// can follow.
class ArchitectureNodeItem : public QGraphicsRectItem {
 public:
  ArchitectureNodeItem(int archNode, const QRectF& rect, std::function<void(int)> moved);

  int archNode() const { return archNode_; }
  void setMovable(bool on);

 protected:
  QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

 private:
  int archNode_;
  std::function<void(int)> moved_;
};

}  // namespace tmsarch::ui
