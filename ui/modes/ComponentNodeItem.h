#pragma once

#include <QGraphicsEllipseItem>

#include "core/model/Component.h"

namespace tmsarch::ui {

// A component in the constraint-graph editor: a disc in its kind's colour
// with the id, a small pump mark when it carries one, and a ring in the
// colour of its coolant group in the mode shown (grey when idle).
class ComponentNodeItem : public QGraphicsEllipseItem {
 public:
  static constexpr double kRadius = 30;
  enum { Type = UserType + 1 };

  ComponentNodeItem(int component, const Component& data, const QColor& groupColour);
  int type() const override { return Type; }
  int component() const { return component_; }

 private:
  int component_;
};

}  // namespace tmsarch::ui
