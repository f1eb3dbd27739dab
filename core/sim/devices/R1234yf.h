#pragma once

// Saturation properties of the refrigerant R1234yf (2,3,3,3-tetrafluoropropene)
// between -40 and 80 degC, for the heat-pump law (docs/method.md#heat-pump).
//
// Source: the Helmholtz equation of state of Richter, McLinden, Lemmon,
// J. Chem. Eng. Data 56 (2011) 3254, as coded in CoolProp's fluid file
// dev/fluids/R1234yf.json (the version before CoolProp moved to the 2022
// Lemmon-Akasaka formulation). The nodes every 5 K were computed from that
// equation of state (phase equilibrium solved to 1e-12); they reproduce the
// 10 K table of the project's physics data and CoolProp's saturation
// ancillaries (p within 0.002 %, vapour density within 0.13 %). The newer
// Lemmon-Akasaka formulation (Int. J. Thermophys. 43 (2022) 119, CoolProp's
// current file) differs from these nodes by at most 0.12 % in p, 0.21 % in
// rho_g and 0.6 kJ/kg in h between -30 and 65 degC: far inside the
// uncertainty of the compressor efficiencies.
// Enthalpy reference state: IIR, h = 200 kJ/kg and s = 1 kJ/(kg K) for the
// saturated liquid at 0 degC.
//
// Between nodes the functions use a C1 monotone piecewise cubic (Fritsch-
// Carlson / PCHIP): on ln p and ln rho, which are close to linear in T, and
// on h directly. PCHIP keeps monotone data monotone (p, rho and h_f rise with
// T everywhere; h_g rises up to its maximum near 76 degC), so the heat-pump
// balances built on these functions stay monotone and their solution unique.
// Outside [-40, 80] degC every function returns its end value: the heat pump
// keeps its evaporating and condensing temperatures inside that range, and a
// constant is the only extension that cannot invent a trend.

namespace tmsarch::r1234yf {

inline constexpr double kMinTemperature_C = -40;
inline constexpr double kMaxTemperature_C = 80;

// Everything the heat-pump cycle needs at one saturation temperature, from one
// table look-up and without any exp: callers take exp only of the logarithms
// they need (or of their differences, e.g. a pressure ratio).
struct SaturationLogs {
  double lnPressure_Pa = 0;
  double lnVapourDensity_kg_per_m3 = 0;
  double liquidEnthalpy_J_per_kg = 0;
  double vapourEnthalpy_J_per_kg = 0;
};

SaturationLogs saturationLogs(double temperature_C);

double saturationPressure_Pa(double temperature_C);
double vapourDensity_kg_per_m3(double temperature_C);
double liquidEnthalpy_J_per_kg(double temperature_C);
double vapourEnthalpy_J_per_kg(double temperature_C);

// Isentropic compression of saturated vapour at the evaporating temperature
// T_e to the saturation pressure of the condensing temperature T_c, from the
// same equation of state (generated table R1234yfCompressionTable.h, by
// r1234yf_compression.py beside it): the enthalpy rise divided by
// ln(p_sat(T_c) / p_sat(T_e)), so that the rise itself is this times the
// difference of the two lnPressure_Pa of SaturationLogs and vanishes exactly
// at zero lift. The quotient is smooth and nearly flat (16-18 kJ/kg), so a C1
// bicubic Hermite interpolation on the 5 K grid reproduces the equation of
// state to about 0.01 %. Both temperatures are clamped to [-40, 80] degC.
// Where the isentrope ends inside the two-phase dome (R1234yf's
// saturated-vapour entropy rises with temperature between about -10 and
// 60 degC) the end state is the wet mixture.
double isentropicRisePerLogRatio_J_per_kg(double evaporating_C, double condensing_C);

}  // namespace tmsarch::r1234yf
