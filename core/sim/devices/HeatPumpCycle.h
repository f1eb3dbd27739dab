#pragma once

#include <limits>

#include <string>

// The vapour-compression heat pump between the liquid-cooled condenser (LCC)
// and the chiller, as one algebraic law (docs/method.md#heat-pump): given the
// compressor speed demand and the coolant on both exchangers it returns the
// steady refrigerant operating point. The refrigerant loop is far faster
// than the coolant loops, so it is taken as quasi-steady; the thermal model
// evaluates this law in every right-hand-side call.

namespace tmsarch {

struct CompressorParameters {
  double max_power_W = 6000;  // electric input limit
  double displacement_cm3 = 33;
  double max_speed_rpm = 8600;
  // Volumetric efficiency eta_v = clamp(nominal - slope * (p_c / p_e - 1), 0.3, 1):
  // re-expansion of the clearance gas grows with the pressure ratio.
  double volumetric_efficiency_nominal = 0.92;
  double volumetric_efficiency_slope = 0.03;
  // Isentropic efficiency of the compression, a function of the pressure
  // ratio Pi = p_c / p_e alone: eta_is = peak * exp(-falloff * ln(Pi / best_ratio)^2),
  // highest where Pi matches the scroll's built-in ratio and falling on
  // either side (over- and under-compression, leakage).
  double isentropic_efficiency_peak = 0.665;
  double isentropic_best_ratio = 2.2;
  double isentropic_falloff = 0.317;
  double motor_efficiency = 0.9;   // shaft power / electric input, motor and inverter
  double max_condensing_C = 65;    // high-pressure cut-out
  double min_evaporating_C = -30;  // low-pressure cut-out
  double min_lift_K = 5;           // T_c - T_e the compressor work is computed with is never below this
};

// One refrigerant-to-coolant side, lumped over every exchanger of that side:
// G = sum eps_i * C_i with eps_i = 1 - exp(-UA_i / C_i) (refrigerant at
// saturation, C_i = coolant capacity rate); inlet = G-weighted coolant inlet
// temperature. G = 0 means no coolant flow.
struct ExchangerSide {
  double conductance_W_per_K = 0;
  double inlet_C = 0;
};

// What sets the compressor speed: the request itself (Speed), or the largest
// speed at which electric power, condensing or evaporating temperature stays
// within its limit.
enum class HeatPumpLimit { Off, Speed, Power, Condensing, Evaporating };

struct HeatPumpPoint {
  HeatPumpLimit limit = HeatPumpLimit::Off;
  double speedShare = 0;  // of max_speed_rpm
  double condensing_C = 0, evaporating_C = 0;
  double condenser_W = 0;   // into the condenser coolant
  double evaporator_W = 0;  // out of the chiller coolant
  double power_W = 0;       // compressor electric input
  double massFlow_kg_per_s = 0;
  bool running() const { return speedShare > 0; }
  double heatingCop() const { return power_W > 0 ? condenser_W / power_W : 0.0; }
  double coolingCop() const { return power_W > 0 ? evaporator_W / power_W : 0.0; }
};

// Where a search for the next operating point may start: the evaporating
// and condensing temperatures of a nearby earlier point (NaN for none).
struct HeatPumpHint {
  double evaporating_C = std::numeric_limits<double>::quiet_NaN();
  double condensing_C = std::numeric_limits<double>::quiet_NaN();
  bool speedLimited = false;  // that point ran at the requested speed
};

// The operating point at the speed share `demand` (0..1, values above 1 count
// as 1), reduced to the largest speed within the limits. Off (all zero) when
// demand <= 0 or either side has no coolant flow. The result is converged to
// round-off, so finite differences of it are meaningful. The hint only
// starts the search close to the point: the point found is the same to
// round-off with or without it, in far fewer property evaluations (a
// right-hand side later, the point has moved by millikelvin).
HeatPumpPoint solveHeatPump(const CompressorParameters& p, double demand, const ExchangerSide& condenser,
                            const ExchangerSide& evaporator, const HeatPumpHint& hint = {});

// The isentropic efficiency at the pressure ratio p_c / p_e.
double isentropicEfficiency(const CompressorParameters& p, double pressureRatio);

// Electric input per kg of refrigerant compressed from saturated vapour at
// T_e to the saturation pressure at max(T_c, T_e + min_lift_K):
// (h_2s - h_1) / (eta_is * motor_efficiency).
double compressorWork_J_per_kg(const CompressorParameters& p, double evaporating_C, double condensing_C);

// Empty when the parameters make a working compressor, else one sentence
// naming the first bad field, its value and the fix, for the caller to
// prefix with the file and the place it was read from.
std::string compressorParametersError(const CompressorParameters& p);

}  // namespace tmsarch
