#include "ui/results/ArchitectureNodeItem.h"

#include <QCursor>
#include <utility>

namespace tmsarch::ui {

ArchitectureNodeItem::ArchitectureNodeItem(int archNode, const QRectF& rect, std::function<void(int)> moved)
    : QGraphicsRectItem(rect), archNode_(archNode), moved_(std::move(moved)) {
  setFlag(ItemSendsGeometryChanges, true);
}

void ArchitectureNodeItem::setMovable(bool on) {
  setFlag(ItemIsMovable, on);
  if (on)
    setCursor(Qt::OpenHandCursor);
  else
    unsetCursor();
}

QVariant ArchitectureNodeItem::itemChange(GraphicsItemChange change, const QVariant& value) {
  if (change == ItemPositionHasChanged && moved_) moved_(archNode_);
  return QGraphicsRectItem::itemChange(change, value);
}

}  // namespace tmsarch::ui
