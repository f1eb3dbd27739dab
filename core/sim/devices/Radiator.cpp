#include "core/sim/devices/Radiator.h"

#include <algorithm>
#include <cmath>

#include "core/sim/devices/Effectiveness.h"

namespace tmsarch {
Radiator::Parameters Radiator::Parameters::of(const Component& c) {
  Parameters p;
  p.uaNominal_W_per_K = c.param("ua_nominal_W_per_K");
  p.airNominal_kg_per_s = c.param("air_nominal_kg_per_s");
  p.uaExponent = c.param("ua_air_exponent");
  p.fanAir_kg_per_s = c.param("fan_air_kg_per_s");
  p.ramArea_m2 = c.param("ram_area_m2");
  return p;
}

Radiator::Radiator(const Parameters& p, double airDensity, const CoolantNetwork& coolant, int component, int element)
    : p_(p), airDensity_(airDensity), coolant_(coolant), component_(component), element_(element) {}

void Radiator::setMode(const ModeConditions&, const PlantMode& mode) {
  // The fan runs while the radiator serves an active group.
  fanOn_ = component_ < static_cast<int>(mode.groupOfComponent.size()) && mode.groupOfComponent[component_] >= 0;
}

// Fan and ram pressure rises add, and the core's pressure drop grows with
// the square of the air flow, so the flows add in quadrature.
double Radiator::airFlow_kg_per_s(double v) const {
  const double fan = fanOn_ ? p_.fanAir_kg_per_s : 0.0;
  const double ram = airDensity_ * p_.ramArea_m2 * std::max(0.0, v);
  return std::sqrt(fan * fan + ram * ram);
}

void Radiator::evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const {
  if (element_ < 0) return;
  const double air = airFlow_kg_per_s(in.speed_mps);
  if (air <= 0) return;
  const double ua = p_.uaNominal_W_per_K * std::pow(air / p_.airNominal_kg_per_s, p_.uaExponent);
  const double cAir = air * kAirCp_J_per_kgK;
  const double c = coolant_.capacityRate_W_per_K(element_);
  const int cell = coolant_.firstCell(element_);
  double toCoolant;
  if (c > 0) {
    const double cMin = std::min(c, cAir), cMax = std::max(c, cAir);
    toCoolant = effectiveness::crossflowUnmixed(ua / cMin, cMin / cMax) * cMin *
                (in.ambient_C - coolant_.inflowTemperature(element_, y));
  } else {
    toCoolant = effectiveness::reservoir(ua / cAir) * cAir * (in.ambient_C - y[cell]);
  }
  out.heat[cell] += toCoolant;
  (*out.boundary)[static_cast<int>(BoundaryChannel::RadiatorAir)] += toCoolant;
}

void Radiator::declareDependencies(SparsityBuilder& s) const {
  if (element_ < 0) return;
  const int cell = coolant_.firstCell(element_);
  s.add(cell, cell);
  for (int c : coolant_.inflowCells(element_)) s.add(cell, c);
}

}  // namespace tmsarch
