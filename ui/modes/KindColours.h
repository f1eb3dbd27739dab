#pragma once

#include <QColor>

#include "core/model/Component.h"

namespace tmsarch::ui {

// One colour per component kind, shared by the mode editor and the
// architecture view so a component looks the same everywhere.
QColor kindColour(ComponentKind kind);
// Distinct colours for coolant groups 0, 1, 2, ... (cycled).
QColor groupColour(int group);

}  // namespace tmsarch::ui
