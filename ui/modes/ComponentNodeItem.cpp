#include "ui/modes/ComponentNodeItem.h"

#include <QBrush>
#include <QFont>
#include <QPen>

#include "core/model/ComponentKinds.h"
#include "ui/modes/KindColours.h"

namespace tmsarch::ui {

ComponentNodeItem::ComponentNodeItem(int component, const Component& data, const QColor& groupColour)
    : QGraphicsEllipseItem(-kRadius, -kRadius, 2 * kRadius, 2 * kRadius), component_(component) {
  setBrush(kindColour(data.kind));
  setPen(QPen(groupColour, 4));
  setZValue(1);
  auto* label = new QGraphicsSimpleTextItem(QString::fromStdString(data.id), this);
  QFont font = label->font();
  font.setBold(true);
  label->setFont(font);
  label->setPos(-label->boundingRect().width() / 2, -label->boundingRect().height() / 2);
  QString tip = QStringLiteral("%1 (%2)\n%3")
                    .arg(QString::fromStdString(data.id), QString::fromStdString(data.name),
                         QString::fromUtf8(kindName(data.kind).data()));
  if (data.pump) {
    tip += QStringLiteral("\npump at the %1").arg(QString::fromUtf8(pumpSideName(data.pump->side).data()));
    // A small "P" badge so pumped components are visible at a glance: every
    // group needs one (docs/method.md#modes-and-groups).
    auto* badge = new QGraphicsEllipseItem(kRadius * 0.45, -kRadius * 1.05, 18, 18, this);
    badge->setBrush(Qt::white);
    badge->setPen(QPen(Qt::black, 1));
    auto* p = new QGraphicsSimpleTextItem(QStringLiteral("P"), badge);
    p->setPos(kRadius * 0.45 + 4, -kRadius * 1.05 + 1);
  }
  tip += QStringLiteral("\nDrag to another component to add a heat transfer.");
  setToolTip(tip);
}

}  // namespace tmsarch::ui
