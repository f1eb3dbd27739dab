#include "core/sim/devices/Cabin.h"

#include <algorithm>

#include "core/sim/devices/Effectiveness.h"

namespace tmsarch {
Cabin::Parameters Cabin::Parameters::of(const Component& c, double airDensity) {
  Parameters p;
  p.hxUa_W_per_K = c.param("hx_ua_W_per_K");
  p.blower_kg_per_s = c.param("blower_kg_per_s");
  p.freshShare = c.param("fresh_air_share");
  p.airCapacity_J_per_K = c.param("air_volume_m3") * airDensity * kAirCp_J_per_kgK;
  p.interiorCapacity_J_per_K = c.param("interior_J_per_K");
  p.airInterior_W_per_K = c.param("air_interior_W_per_K");
  p.shellCapacity_J_per_K = c.param("shell_J_per_K");
  p.airShell_W_per_K = c.param("air_shell_W_per_K");
  p.envelopeUa_W_per_K = c.param("envelope_ua_W_per_K");
  p.envelopeUaPerKmh = c.param("envelope_ua_per_kmh");
  p.occupant_W = c.param("occupant_W");
  return p;
}

Cabin::Cabin(const Parameters& p, const CoolantNetwork& coolant, int element, double initial_C, StateRegistry& states)
    : p_(p), coolant_(coolant), element_(element) {
  air_ = states.add({"cabin.air", p.airCapacity_J_per_K, initial_C, 0});
  states.add({"cabin.interior", p.interiorCapacity_J_per_K, initial_C, 0});
  states.add({"cabin.shell", p.shellCapacity_J_per_K, initial_C, 0});
}

void Cabin::evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const {
  const double ta = y[air_], ti = y[air_ + 1], ts = y[air_ + 2];
  const double blower = in.cabinOn ? p_.blower_kg_per_s : 0.0;
  const double cAir = blower * kAirCp_J_per_kgK;
  const double tMix = (1.0 - p_.freshShare) * ta + p_.freshShare * in.ambient_C;
  double toAir = 0;
  if (cAir > 0 && element_ >= 0) {
    const double c = coolant_.capacityRate_W_per_K(element_);
    if (c > 0) {
      const double cMin = std::min(c, cAir), cMax = std::max(c, cAir);
      toAir = effectiveness::counterflow(p_.hxUa_W_per_K / cMin, cMin / cMax) * cMin *
              (coolant_.inflowTemperature(element_, y) - tMix);
    } else {
      // Stagnant coolant in the core: a mass the air stream passes.
      toAir = effectiveness::reservoir(p_.hxUa_W_per_K / cAir) * cAir * (y[coolant_.firstCell(element_)] - tMix);
    }
    out.heat[coolant_.firstCell(element_)] -= toAir;
  }
  const double fresh = blower * p_.freshShare * kAirCp_J_per_kgK * (in.ambient_C - ta);
  const double envelope = (p_.envelopeUa_W_per_K + p_.envelopeUaPerKmh * in.speed_mps * 3.6) * (in.ambient_C - ts);
  const double occupant = in.driving && in.cabinOn ? p_.occupant_W : 0.0;
  const double airToInterior = p_.airInterior_W_per_K * (ta - ti);
  const double airToShell = p_.airShell_W_per_K * (ta - ts);
  out.heat[air_] += toAir + fresh + occupant - airToInterior - airToShell;
  out.heat[air_ + 1] += airToInterior + in.solar_W;
  out.heat[air_ + 2] += airToShell + envelope;
  auto& b = *out.boundary;
  b[static_cast<int>(BoundaryChannel::CabinFreshAir)] += fresh;
  b[static_cast<int>(BoundaryChannel::CabinEnvelope)] += envelope;
  b[static_cast<int>(BoundaryChannel::Occupant)] += occupant;
  b[static_cast<int>(BoundaryChannel::Solar)] += in.solar_W;
  out.report->cabinHeat_W += toAir;
}

void Cabin::declareDependencies(SparsityBuilder& s) const {
  const std::vector<int> lumps{air_, air_ + 1, air_ + 2};
  s.addAll(lumps, lumps);
  if (element_ < 0) return;
  const int cell = coolant_.firstCell(element_);
  std::vector<int> columns{air_, cell};
  for (int c : coolant_.inflowCells(element_)) columns.push_back(c);
  s.addAll(std::vector<int>{air_, cell}, columns);
}

}  // namespace tmsarch
