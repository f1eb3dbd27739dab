#include "core/sim/devices/Heater.h"

namespace tmsarch {

Heater::Heater(double rating_W, double outletSetpoint_C, const CoolantNetwork& coolant, int component, int element)
    : rating_(rating_W), setpoint_(outletSetpoint_C), coolant_(coolant), component_(component), element_(element) {}

void Heater::setMode(const ModeConditions&, const PlantMode& mode) {
  active_ = component_ < static_cast<int>(mode.groupOfComponent.size()) && mode.groupOfComponent[component_] >= 0;
}

void Heater::evaluate(const double*, const DeviceInputs&, DeviceOutputs& out) const {
  const double p = power_W();
  if (p <= 0) return;
  out.heat[coolant_.firstCell(element_)] += p;
  (*out.boundary)[static_cast<int>(BoundaryChannel::Heater)] += p;
  out.report->heater_W += p;
  out.report->electric_W += p;
}

void Heater::declareDependencies(SparsityBuilder&) const {}

}  // namespace tmsarch
