#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/model/Component.h"

namespace tmsarch {

// One parameter a component kind accepts, with its default and the range a
// physical value must lie in (inclusive). Units are part of the name.
struct ParameterSpec {
  std::string_view name;
  double defaultValue;
  double min;
  double max;
  std::string_view description;
};

std::string_view kindName(ComponentKind kind);  // "battery"
std::optional<ComponentKind> kindFromName(std::string_view name);
std::span<const ComponentKind> allKinds();

// Every parameter of a kind: the common hydraulic ones first, then the
// device's own.
std::span<const ParameterSpec> kindParameters(ComponentKind kind);
const ParameterSpec* findKindParameter(ComponentKind kind, std::string_view name);

std::string_view pumpSideName(PumpSide side);  // "inlet" | "outlet"
std::optional<PumpSide> pumpSideFromName(std::string_view name);

}  // namespace tmsarch
