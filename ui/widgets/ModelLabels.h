#pragma once

#include <QString>
#include <utility>
#include <vector>

#include "core/model/Mode.h"

namespace tmsarch::ui {

// Display texts of the mode-condition enums, in enum order, as the mode
// table of the paper writes them.
const std::vector<std::pair<Season, QString>>& seasonLabels();
const std::vector<std::pair<VehicleState, QString>>& vehicleLabels();
const std::vector<std::pair<CabinNeed, QString>>& cabinNeedLabels();
const std::vector<std::pair<ThermalAction, QString>>& actionLabels();

QString modeTitle(const Mode& mode);  // "Mode 3 — winter, DT and battery to RAD2"

}  // namespace tmsarch::ui
