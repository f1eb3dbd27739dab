#include "core/sim/devices/Battery.h"

#include <algorithm>
#include <cmath>

#include "core/sim/devices/Effectiveness.h"

namespace tmsarch {
namespace {

constexpr double kKelvin = 273.15;
constexpr double kJoulePerKwh = 3.6e6;
// A state of charge is known to far better than a temperature in kelvin.
constexpr double kSocTolerance = 1e-6;

}  // namespace

Battery::Parameters Battery::Parameters::of(const Component& c) {
  Parameters p;
  p.capacity_kWh = c.param("capacity_kWh");
  p.voltage_V = c.param("voltage_V");
  p.r25_Ohm = c.param("r25_mOhm") * 1e-3;
  p.beta_K = c.param("beta_K");
  p.heatCapacity_J_per_K = c.param("pack_mass_kg") * c.param("specific_heat_J_per_kgK");
  p.plateUa_W_per_K = c.param("plate_ua_W_per_K");
  p.ambientUa_W_per_K = c.param("ambient_ua_W_per_K");
  return p;
}

Battery::Battery(const Parameters& p, double share, const ChargingParameters& charging, const CoolantNetwork& coolant,
                 int element, double initial_C, double initialSoc, StateRegistry& states)
    : p_(p), share_(share), charging_(charging), coolant_(coolant), element_(element) {
  state_ = states.add({"battery", p.heatCapacity_J_per_K, initial_C, 0});
  soc_ = states.add({"soc", 0, initialSoc, kSocTolerance});
}

// The charger ramps down over the last 0.2 % of charge rather than
// stopping at once: a jump of tens of kilowatts inside a solver step would
// cost the integration its accuracy for nothing.
double Battery::chargePower_W(double soc) const {
  constexpr double kRampDownSoc = 0.002;
  const ChargingParameters& c = charging_;
  if (soc >= c.end_soc + kRampDownSoc) return 0.0;
  if (soc >= c.end_soc) return c.end_power_kW * 1e3 * (1.0 - (soc - c.end_soc) / kRampDownSoc);
  if (soc <= c.taper_soc || c.end_soc <= c.taper_soc) return c.power_kW * 1e3;
  const double f = (soc - c.taper_soc) / (c.end_soc - c.taper_soc);
  return (c.power_kW + f * (c.end_power_kW - c.power_kW)) * 1e3;
}

void Battery::evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const {
  const double tb = y[state_];
  const double soc = y[soc_];
  const DeviceReport& rep = *out.report;
  // Power at the pack terminals, positive when discharging. The report
  // holds the auxiliaries and the thermal system's electric load by now;
  // while charging, the charger supplies them too.
  const double loads = rep.electric_W * share_;
  double terminal = 0;
  double charge = 0;
  if (in.charging) {
    charge = chargePower_W(soc) * share_;
    terminal = -(charge - loads);
  } else {
    terminal = in.load.batteryTraction_W * share_ + loads;
  }
  const double current = terminal / p_.voltage_V;
  const double r = p_.r25_Ohm * std::exp(p_.beta_K * (1.0 / (tb + kKelvin) - 1.0 / 298.15));
  const double joule = current * current * r;
  double toCoolant = 0;
  if (element_ >= 0) {
    const double c = coolant_.capacityRate_W_per_K(element_);
    toCoolant = effectiveness::fromMass(p_.plateUa_W_per_K, c, tb, coolant_.inflowTemperature(element_, y),
                                        y[coolant_.firstCell(element_)]);
    out.heat[coolant_.firstCell(element_)] += toCoolant;
  }
  const double ambient = p_.ambientUa_W_per_K * (in.ambient_C - tb);
  out.heat[state_] += joule - toCoolant + ambient;
  out.heat[soc_] += -terminal / (p_.capacity_kWh * kJoulePerKwh);
  (*out.boundary)[static_cast<int>(BoundaryChannel::BatteryJoule)] += joule;
  (*out.boundary)[static_cast<int>(BoundaryChannel::PackAmbient)] += ambient;
  out.report->batteryJoule_W += joule;
  out.report->batteryHeat_W -= toCoolant;
  out.report->chargePower_W += charge;
}

void Battery::declareDependencies(SparsityBuilder& s) const {
  s.add(state_, state_);
  s.add(state_, soc_);
  s.add(soc_, soc_);
  for (int c : electricColumns_) {
    s.add(state_, c);
    s.add(soc_, c);
  }
  if (element_ < 0) return;
  const int cell = coolant_.firstCell(element_);
  const auto& inflow = coolant_.inflowCells(element_);
  for (int row : {state_, cell}) {
    s.add(row, state_);
    s.add(row, cell);
    for (int c : inflow) s.add(row, c);
  }
}

}  // namespace tmsarch
