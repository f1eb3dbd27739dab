#pragma once

#include <QGraphicsPathItem>

namespace tmsarch::ui {

// A required heat transfer A -> B: an arrow between the two node circles,
// bent to one side when the opposite transfer exists too so both stay
// visible and clickable.
class HeatTransferItem : public QGraphicsPathItem {
 public:
  enum { Type = UserType + 2 };

  HeatTransferItem(int edge, QPointF from, QPointF to, double nodeRadius, bool bend, const QColor& colour);
  int type() const override { return Type; }
  int edge() const { return edge_; }
  QPainterPath shape() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  int edge_;
  QColor colour_;
};

}  // namespace tmsarch::ui
