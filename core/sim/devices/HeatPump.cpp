#include "core/sim/devices/HeatPump.h"

#include <algorithm>
#include <cmath>

namespace tmsarch {

CompressorParameters compressorParameters(const HeatPumpParameters& p) {
  CompressorParameters c;
  c.max_power_W = p.max_power_W;
  c.displacement_cm3 = p.displacement_cm3;
  c.max_speed_rpm = p.max_speed_rpm;
  c.volumetric_efficiency_nominal = p.volumetric_efficiency;
  c.volumetric_efficiency_slope = p.volumetric_efficiency_slope;
  c.isentropic_efficiency_peak = p.isentropic_efficiency;
  c.isentropic_best_ratio = p.isentropic_efficiency_best_ratio;
  c.isentropic_falloff = p.isentropic_efficiency_falloff;
  c.motor_efficiency = p.motor_efficiency;
  c.max_condensing_C = p.max_condensing_C;
  c.min_evaporating_C = p.min_evaporating_C;
  c.min_lift_K = p.min_lift_K;
  return c;
}

HeatPump::HeatPump(const HeatPumpParameters& p, std::vector<Exchanger> condensers, std::vector<Exchanger> chillers,
                   const CoolantNetwork& coolant)
    : compressor_(compressorParameters(p)),
      condensers_(std::move(condensers)),
      chillers_(std::move(chillers)),
      coolant_(coolant) {}

void HeatPump::setMode(const ModeConditions&, const PlantMode&) {
  bool condenserFlows = false, chillerFlows = false;
  inputCells_.clear();
  for (const auto* list : {&condensers_, &chillers_})
    for (const Exchanger& x : *list) {
      if (!coolant_.flowing(x.element)) continue;
      (list == &condensers_ ? condenserFlows : chillerFlows) = true;
      inputCells_.push_back(coolant_.firstCell(x.element));
    }
  available_ = condenserFlows && chillerFlows;
  condenserConductance_.clear();
  chillerConductance_.clear();
  for (const Exchanger& x : condensers_) condenserConductance_.push_back(conductance(x));
  for (const Exchanger& x : chillers_) chillerConductance_.push_back(conductance(x));
}

// The exchanger's coolant is one well-mixed volume whose temperature is its
// outlet. Heat passes between it and the refrigerant at saturation through
// the conductance G = C eps / (1 - eps), eps = 1 - exp(-UA / C): in steady
// state the volume then sits at T_in + eps (T_sat - T_in) and receives
// exactly the epsilon-NTU heat eps C (T_sat - T_in), while in a transient
// (hot coolant left in the LCC by the previous mode) heat still flows only
// from the warmer to the colder side. Less coolant flow gives a smaller
// eps C, so a starved loop still costs capacity.
double HeatPump::conductance(const Exchanger& x) const {
  const double c = coolant_.capacityRate_W_per_K(x.element);
  if (c <= 0) return 0.0;
  constexpr double kMaxNtu = 30.0;  // eps = 1 - 1e-13: beyond, the volume is at T_sat anyway
  return c * std::expm1(std::min(x.ua_W_per_K / c, kMaxNtu));
}

// The refrigerant sees every exchanger of a side in parallel at one
// saturation temperature: the side acts as one exchanger whose conductance
// is the sum of theirs and whose coolant temperature is their
// conductance-weighted mean.
ExchangerSide HeatPump::side(const std::vector<Exchanger>& exchangers, const std::vector<double>& conductances,
                             const double* y) const {
  ExchangerSide s;
  double weighted = 0;
  for (std::size_t i = 0; i < exchangers.size(); ++i) {
    const double g = conductances[i];
    if (g <= 0) continue;
    s.conductance_W_per_K += g;
    weighted += g * y[coolant_.firstCell(exchangers[i].element)];
  }
  if (s.conductance_W_per_K > 0) s.inlet_C = weighted / s.conductance_W_per_K;
  return s;
}

HeatPumpPoint HeatPump::operatingPoint(const double* y) const {
  if (!available_ || demand_ <= 0) return {};
  const HeatPumpPoint point = solveHeatPump(compressor_, demand_, side(condensers_, condenserConductance_, y),
                                            side(chillers_, chillerConductance_, y), hint_);
  if (point.running())
    hint_ = HeatPumpHint{point.evaporating_C, point.condensing_C, point.limit == HeatPumpLimit::Speed};
  return point;
}

void HeatPump::evaluate(const double* y, const DeviceInputs&, DeviceOutputs& out) const {
  const HeatPumpPoint hp = operatingPoint(y);
  if (!hp.running()) return;
  for (std::size_t i = 0; i < condensers_.size(); ++i) {
    const int cell = coolant_.firstCell(condensers_[i].element);
    out.heat[cell] += condenserConductance_[i] * (hp.condensing_C - y[cell]);
  }
  for (std::size_t i = 0; i < chillers_.size(); ++i) {
    const int cell = coolant_.firstCell(chillers_[i].element);
    out.heat[cell] -= chillerConductance_[i] * (y[cell] - hp.evaporating_C);
  }
  (*out.boundary)[static_cast<int>(BoundaryChannel::Compressor)] += hp.power_W;
  DeviceReport& r = *out.report;
  r.compressor_W += hp.power_W;
  r.compressorSpeed = hp.speedShare;
  r.condensing_C = hp.condensing_C;
  r.evaporating_C = hp.evaporating_C;
  r.condenser_W += hp.condenser_W;
  r.chiller_W += hp.evaporator_W;
  r.electric_W += hp.power_W;
}

void HeatPump::declareDependencies(SparsityBuilder& s) const {
  if (!available_) return;
  s.addAll(inputCells_, inputCells_);
}

}  // namespace tmsarch
