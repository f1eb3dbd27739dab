#include "core/model/TuningSettings.h"

#include "core/model/Project.h"
#include "core/model/ProjectSchema.h"

namespace tmsarch {

// The names are the project file's (model/ProjectSchema.h).
std::string_view tunableKindName(TunableKind kind) {
  return schema::nameOf(schema::kTunableKinds, int(kind));
}

std::optional<TunableKind> tunableKindFromName(std::string_view name) {
  for (const auto& e : schema::kTunableKinds)
    if (name == e.name) return static_cast<TunableKind>(e.value);
  return std::nullopt;
}

double studiedValue(const Project& project, const TunableQuantity& quantity) {
  switch (quantity.kind) {
    case TunableKind::PumpHead: return 1.0;
    case TunableKind::BatteryHeatSupply: return project.parameters.control.battery_heat_supply_C;
    case TunableKind::BatteryCoolSupply: return project.parameters.control.battery_cool_supply_C;
  }
  return 0.0;
}

double nominalValue(const Project& project, const TunableQuantity& quantity) {
  return quantity.nominal.value_or(studiedValue(project, quantity));
}

std::string tunableLabel(const TunableQuantity& quantity) {
  std::string label(tunableKindName(quantity.kind));
  if (quantity.kind == TunableKind::PumpHead) label += " mode " + std::to_string(quantity.mode) + " " + quantity.pump;
  return label;
}

}  // namespace tmsarch
