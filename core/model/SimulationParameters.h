#pragma once

namespace tmsarch {

// Global simulation parameters (SPEC 7.8). Device parameters live on the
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

struct HeatPumpParameters {
  double max_power_W = 6000;
  double second_law_efficiency = 0.45;
  double condenser_approach_K = 8;   // T_cond = T(LCC inflow) + this
  double evaporator_approach_K = 8;  // T_evap = T(CHL inflow) - this
  double max_cop = 6;
  bool operator==(const HeatPumpParameters&) const = default;
};

struct ControlParameters {
  double cabin_kp_per_K = 0.15;  // compressor duty per K of cabin error
  double cabin_ti_s = 120;       // integral time
  double charge_kp_per_K = 0.1;  // charging mode: PI on LCC outlet temperature
  double charge_ti_s = 60;
  double charge_supply_C = 40;  // battery-heating supply temperature
  double sample_s = 1.0;        // controller and supervisor sample period
  double hysteresis_K = 2.0;    // mode-selection hysteresis
  double min_dwell_s = 10.0;    // minimum time in a mode before switching
  bool operator==(const ControlParameters&) const = default;
};

struct SimulationParameters {
  VehicleParameters vehicle;
  CoolantParameters coolant;
  LineParameters lines;
  LossCoefficients losses;
  HeatPumpParameters heatPump;
  ControlParameters control;
  double relative_tolerance = 1e-5;
  double absolute_tolerance_K = 1e-4;
  bool operator==(const SimulationParameters&) const = default;
};

}  // namespace tmsarch
