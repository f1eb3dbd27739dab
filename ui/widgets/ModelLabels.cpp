#include "ui/widgets/ModelLabels.h"

namespace tmsarch::ui {

const std::vector<std::pair<Season, QString>>& seasonLabels() {
  static const std::vector<std::pair<Season, QString>> labels{{Season::Winter, QStringLiteral("winter")},
                                                              {Season::Summer, QStringLiteral("summer")},
                                                              {Season::Charging, QStringLiteral("charging")}};
  return labels;
}

const std::vector<std::pair<VehicleState, QString>>& vehicleLabels() {
  static const std::vector<std::pair<VehicleState, QString>> labels{
      {VehicleState::Driving, QStringLiteral("driving")}, {VehicleState::Charging, QStringLiteral("charging")}};
  return labels;
}

const std::vector<std::pair<CabinNeed, QString>>& cabinNeedLabels() {
  static const std::vector<std::pair<CabinNeed, QString>> labels{{CabinNeed::Heat, QStringLiteral("heat")},
                                                                 {CabinNeed::Cool, QStringLiteral("cool")},
                                                                 {CabinNeed::Off, QStringLiteral("off (empty)")}};
  return labels;
}

const std::vector<std::pair<ThermalAction, QString>>& actionLabels() {
  static const std::vector<std::pair<ThermalAction, QString>> labels{
      {ThermalAction::HeatActive, QStringLiteral("heat (active)")},
      {ThermalAction::HeatPassive, QStringLiteral("heat (passive)")},
      {ThermalAction::CoolActive, QStringLiteral("cool (active)")},
      {ThermalAction::CoolPassive, QStringLiteral("cool (passive)")},
      {ThermalAction::Neutral, QStringLiteral("neutral")},
      {ThermalAction::Off, QStringLiteral("off")}};
  return labels;
}

QString modeTitle(const Mode& mode) {
  QString title = QStringLiteral("Mode %1").arg(mode.number);
  if (!mode.name.empty()) title += QStringLiteral(" — ") + QString::fromStdString(mode.name);
  return title;
}

}  // namespace tmsarch::ui
