#pragma once

namespace tmsarch {

// Global simulation parameters (resources/calibration.md). Device parameters live on the
// components (ComponentKinds.h); these are the ones that belong to the
// vehicle, the coolant, the lines, the heat pump and the controllers.
struct VehicleParameters {
  double mass_kg = 3084;  // 2948 kg curb + cargo
  double drag_coefficient = 0.426;
  double frontal_area_m2 = 3.435;
  double rolling_resistance = 0.009;
  double drivetrain_efficiency = 0.90;  // motor, inverter, gearbox
  double regen_share = 0.7;             // share of braking power recovered
  double aux_load_W = 500;
  double air_density_kg_per_m3 = 1.2;
  bool operator==(const VehicleParameters&) const = default;
};

struct CoolantParameters {
  double density_kg_per_m3 = 1070;  // 50/50 ethylene glycol
  double cp_J_per_kgK = 3400;
  bool operator==(const CoolantParameters&) const = default;
};

struct LineParameters {
  double bore_mm = 19;
  double length_m = 1.0;          // default length of every line
  double loss_ua_W_per_K = 0.5;   // to the surroundings, per line
  double friction_factor = 0.03;  // Darcy friction factor for K = f L / D
  int cells = 1;                  // thermal cells per line (transport delay)
  bool operator==(const LineParameters&) const = default;
};

struct LossCoefficients {
  double t_junction = 1.0;
  double cross_junction = 1.5;
  double open_valve = 2.0;
  double laminar_kPa_per_Lpm = 0.01;  // small linear term R for regularity
  double dead_leg_W_per_K = 0.2;      // stagnant branch to the junction it hangs from
  bool operator==(const LossCoefficients&) const = default;
};

// The vapour-compression cycle between the LCC and the chiller
// (docs/method.md#heat-pump). Sources in resources/calibration.md.
struct HeatPumpParameters {
  double max_power_W = 6000;                  // compressor electric input limit
  double displacement_cm3 = 45;               // swept volume per revolution
  double max_speed_rpm = 8500;                // compressor speed at demand 1
  double volumetric_efficiency = 0.99;        // at pressure ratio 1 ...
  double volumetric_efficiency_slope = 0.04;  // ... falling by this per unit of (pressure ratio - 1)
  // Compressor isentropic efficiency over the pressure ratio Pi (highest at
  // the best ratio, falling as exp(-falloff * ln(Pi / best_ratio)^2)) and the
  // motor and inverter efficiency; the work follows from R1234yf's properties.
  double isentropic_efficiency = 0.665;
  double isentropic_efficiency_best_ratio = 2.2;
  double isentropic_efficiency_falloff = 0.317;
  double motor_efficiency = 0.9;
  double max_condensing_C = 65;    // high-pressure limit
  double min_evaporating_C = -30;  // low-pressure limit
  double min_lift_K = 5;           // smallest T_c - T_e the compressor work is computed with
  bool operator==(const HeatPumpParameters&) const = default;
};

struct ControlParameters {
  double cabin_kp_per_K = 0.15;   // compressor demand per K of cabin error
  double cabin_ti_s = 120;        // integral time
  double battery_kp_per_K = 0.1;  // compressor demand per K of battery-supply error
  double battery_ti_s = 60;
  double battery_heat_supply_C = 35;  // coolant supply target when the mode heats the battery actively
  double battery_cool_supply_C = 20;  // coolant supply target when the mode cools the battery actively
  double heater_kp_per_K = 0.1;       // coolant heater power share per K below its outlet setpoint
  double heater_ti_s = 60;
  double sample_s = 1.0;      // controller and supervisor sample period
  double hysteresis_K = 2.0;  // mode-selection hysteresis
  double min_dwell_s = 10.0;  // minimum time in a mode before switching
  bool operator==(const ControlParameters&) const = default;
};

// DC fast charging in modes whose vehicle state is "charging"
// (docs/method.md#battery): constant power up to the taper state of
// charge, then falling linearly to the end power at the end state of charge,
// where charging stops.
struct ChargingParameters {
  double power_kW = 155;
  double start_soc = 0.2;  // state of charge at the start of a charging scenario (others start at end_soc)
  double taper_soc = 0.5;
  double end_soc = 0.8;
  double end_power_kW = 58;
  bool operator==(const ChargingParameters&) const = default;
};

struct SimulationParameters {
  VehicleParameters vehicle;
  CoolantParameters coolant;
  LineParameters lines;
  LossCoefficients losses;
  HeatPumpParameters heatPump;
  ControlParameters control;
  ChargingParameters charging;
  double relative_tolerance = 3e-7;  // docs/method.md#solver: the loosest that leaves the default ranking unchanged
  double absolute_tolerance_K = 3e-4;
  bool operator==(const SimulationParameters&) const = default;
};

}  // namespace tmsarch
