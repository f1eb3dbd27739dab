#include "ui/modes/KindColours.h"

#include <array>

namespace tmsarch::ui {

QColor kindColour(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::Condenser: return QColor(0xf4, 0xa5, 0x82);   // warm: heat source of the heat pump
    case ComponentKind::Chiller: return QColor(0x92, 0xc5, 0xde);     // cold: heat sink of the heat pump
    case ComponentKind::CabinHx: return QColor(0xfd, 0xdb, 0x6d);     // cabin
    case ComponentKind::Battery: return QColor(0xa6, 0xd9, 0x6a);     // battery
    case ComponentKind::Drivetrain: return QColor(0xc2, 0xa5, 0xcf);  // motors
    case ComponentKind::Radiator: return QColor(0xbd, 0xbd, 0xbd);    // ambient
    case ComponentKind::Heater: return QColor(0xef, 0x8a, 0x62);
    case ComponentKind::HeatSource: return QColor(0xd8, 0xb3, 0x65);
  }
  return Qt::white;
}

QColor groupColour(int group) {
  static const std::array<QColor, 6> colours{QColor(0xd7, 0x30, 0x27), QColor(0x45, 0x75, 0xb4),
                                             QColor(0x1a, 0x98, 0x50), QColor(0xf4, 0x6d, 0x43),
                                             QColor(0x76, 0x2a, 0x83), QColor(0x00, 0x80, 0x80)};
  if (group < 0) return QColor(0x9e, 0x9e, 0x9e);
  return colours[static_cast<std::size_t>(group) % colours.size()];
}

}  // namespace tmsarch::ui
