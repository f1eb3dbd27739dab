#include "ui/modes/HeatTransferItem.h"

#include <QPainter>
#include <QPainterPathStroker>
#include <QStyleOptionGraphicsItem>
#include <QtMath>

namespace tmsarch::ui {

HeatTransferItem::HeatTransferItem(int edge, QPointF from, QPointF to, double nodeRadius, bool bend,
                                   const QColor& colour)
    : edge_(edge), colour_(colour) {
  const QLineF line(from, to);
  const QPointF unit = (to - from) / std::max(1.0, line.length());
  const QPointF normal(-unit.y(), unit.x());
  const QPointF mid = (from + to) / 2 + (bend ? normal * 30.0 : QPointF());
  // Start and end on the node circles, aimed at the control point.
  const QLineF outStart(from, mid), inEnd(to, mid);
  const QPointF start = outStart.pointAt(nodeRadius / std::max(1.0, outStart.length()));
  const QPointF end = inEnd.pointAt((nodeRadius + 2) / std::max(1.0, inEnd.length()));
  QPainterPath path(start);
  path.quadTo(mid, end);
  // Arrow head along the curve's end tangent.
  const QLineF tangent(mid, end);
  const double angle = std::atan2(-tangent.dy(), tangent.dx());
  const double head = 12;
  const QPointF left = end - QPointF(std::cos(angle - M_PI / 7) * head, -std::sin(angle - M_PI / 7) * head);
  const QPointF right = end - QPointF(std::cos(angle + M_PI / 7) * head, -std::sin(angle + M_PI / 7) * head);
  path.moveTo(left);
  path.lineTo(end);
  path.lineTo(right);
  setPath(path);
  setPen(QPen(colour, 3, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  setFlag(ItemIsSelectable);
  setZValue(0);
  setToolTip(QStringLiteral("Heat transfer; select and press Delete to remove."));
}

QPainterPath HeatTransferItem::shape() const {
  QPainterPathStroker stroker;
  stroker.setWidth(14);  // generous hit area so thin arrows are easy to click
  return stroker.createStroke(path());
}

void HeatTransferItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) {
  if (isSelected()) {
    painter->setPen(QPen(QColor(0, 120, 215, 110), 10, Qt::SolidLine, Qt::RoundCap));
    painter->drawPath(path());
  }
  QStyleOptionGraphicsItem plain(*option);
  plain.state &= ~QStyle::State_Selected;  // own highlight instead of the dashed box
  QGraphicsPathItem::paint(painter, &plain, widget);
}

}  // namespace tmsarch::ui
