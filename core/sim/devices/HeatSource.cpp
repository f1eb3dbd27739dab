#include "core/sim/devices/HeatSource.h"

namespace tmsarch {

HeatSource::HeatSource(double heat_W, double capacity_J_per_K, double ua_W_per_K, const CoolantNetwork& coolant,
                       int element, double initial_C, StateRegistry& states)
    : heat_(heat_W), ua_(ua_W_per_K), coolant_(coolant), element_(element) {
  state_ = states.add({"heat_source", capacity_J_per_K, initial_C, 0});
}

void HeatSource::evaluate(const double* y, const DeviceInputs&, DeviceOutputs& out) const {
  const double tm = y[state_];
  const double toCoolant = element_ >= 0 ? ua_ * (tm - y[coolant_.firstCell(element_)]) : 0.0;
  out.heat[state_] += heat_ - toCoolant;
  if (element_ >= 0) out.heat[coolant_.firstCell(element_)] += toCoolant;
  (*out.boundary)[static_cast<int>(BoundaryChannel::HeatSource)] += heat_;
}

void HeatSource::declareDependencies(SparsityBuilder& s) const {
  s.add(state_, state_);
  if (element_ < 0) return;
  const int cell = coolant_.firstCell(element_);
  s.addAll(std::vector<int>{state_, cell}, std::vector<int>{state_, cell});
}

}  // namespace tmsarch
