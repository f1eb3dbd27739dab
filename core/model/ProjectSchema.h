#pragma once

// The project file's vocabulary, shared by the reader, the writer and the
// validator so that names and physical ranges cannot drift apart. Internal
// to the model library.

#include <cstddef>
#include <limits>

#include "core/model/Component.h"
#include "core/model/Mode.h"
#include "core/model/Scenario.h"
#include "core/model/SimulationParameters.h"
#include "core/model/StudySettings.h"
#include "core/model/TuningSettings.h"
#include "core/model/Uncertainty.h"

namespace tmsarch::schema {

inline constexpr const char* kFormat = "tmsarch-project";

struct EnumName {
  int value;
  const char* name;
};

inline constexpr EnumName kSeasons[] = {
    {int(Season::Winter), "winter"}, {int(Season::Summer), "summer"}, {int(Season::Charging), "charging"}};
inline constexpr EnumName kVehicleStates[] = {{int(VehicleState::Driving), "driving"},
                                              {int(VehicleState::Charging), "charging"}};
inline constexpr EnumName kCabinNeeds[] = {
    {int(CabinNeed::Heat), "heat"}, {int(CabinNeed::Cool), "cool"}, {int(CabinNeed::Off), "off"}};
inline constexpr EnumName kActions[] = {
    {int(ThermalAction::HeatActive), "heat-active"}, {int(ThermalAction::HeatPassive), "heat-passive"},
    {int(ThermalAction::CoolActive), "cool-active"}, {int(ThermalAction::CoolPassive), "cool-passive"},
    {int(ThermalAction::Neutral), "neutral"},        {int(ThermalAction::Off), "off"}};
inline constexpr EnumName kScenarioKinds[] = {{int(Scenario::Kind::Fixed), "fixed"},
                                              {int(Scenario::Kind::Dynamic), "dynamic"}};
inline constexpr EnumName kPolicies[] = {
    {int(BranchPolicy::First), "first"}, {int(BranchPolicy::Random), "random"}, {int(BranchPolicy::All), "all"}};

// Tunable quantities of the "tuning" section (docs/method.md#tuning).
inline constexpr EnumName kTunableKinds[] = {{int(TunableKind::PumpHead), "pump_head"},
                                             {int(TunableKind::BatteryHeatSupply), "battery_heat_supply_C"},
                                             {int(TunableKind::BatteryCoolSupply), "battery_cool_supply_C"}};

template <std::size_t N>
const char* nameOf(const EnumName (&table)[N], int value) {
  for (const auto& e : table)
    if (e.value == value) return e.name;
  return "?";
}

// One scalar of a struct with its key in the file and the inclusive range a
// physical value must lie in.
template <typename S>
struct Field {
  const char* key;
  double S::*member;
  double min;
  double max;
  bool required = false;
};

inline constexpr Field<VehicleParameters> kVehicleFields[] = {
    {"mass_kg", &VehicleParameters::mass_kg, 1, 1e6},
    {"drag_coefficient", &VehicleParameters::drag_coefficient, 0, 5},
    {"frontal_area_m2", &VehicleParameters::frontal_area_m2, 0, 100},
    {"rolling_resistance", &VehicleParameters::rolling_resistance, 0, 1},
    {"drivetrain_efficiency", &VehicleParameters::drivetrain_efficiency, 0.01, 1},
    {"regen_share", &VehicleParameters::regen_share, 0, 1},
    {"aux_load_W", &VehicleParameters::aux_load_W, 0, 1e6},
    {"air_density_kg_per_m3", &VehicleParameters::air_density_kg_per_m3, 0.1, 10},
};
inline constexpr Field<CoolantParameters> kCoolantFields[] = {
    {"density_kg_per_m3", &CoolantParameters::density_kg_per_m3, 1, 1e5},
    {"cp_J_per_kgK", &CoolantParameters::cp_J_per_kgK, 1, 1e5},
};
inline constexpr Field<LineParameters> kLineFields[] = {
    {"bore_mm", &LineParameters::bore_mm, 1, 1000},
    {"length_m", &LineParameters::length_m, 1e-3, 1000},
    {"loss_ua_W_per_K", &LineParameters::loss_ua_W_per_K, 0, 1e4},
    {"friction_factor", &LineParameters::friction_factor, 0, 1},
};
inline constexpr int kMinLineCells = 1;
inline constexpr int kMaxLineCells = 100;
inline constexpr Field<LossCoefficients> kLossFields[] = {
    {"t_junction", &LossCoefficients::t_junction, 0, 1e3},
    {"cross_junction", &LossCoefficients::cross_junction, 0, 1e3},
    {"open_valve", &LossCoefficients::open_valve, 0, 1e3},
    {"laminar_kPa_per_Lpm", &LossCoefficients::laminar_kPa_per_Lpm, 1e-9, 1e3},
    {"dead_leg_W_per_K", &LossCoefficients::dead_leg_W_per_K, 0, 1e4},
};
inline constexpr Field<HeatPumpParameters> kHeatPumpFields[] = {
    {"max_power_W", &HeatPumpParameters::max_power_W, 0, 1e6},
    {"displacement_cm3", &HeatPumpParameters::displacement_cm3, 0.1, 1e4},
    {"max_speed_rpm", &HeatPumpParameters::max_speed_rpm, 1, 1e6},
    {"volumetric_efficiency", &HeatPumpParameters::volumetric_efficiency, 0.05, 1},
    {"volumetric_efficiency_slope", &HeatPumpParameters::volumetric_efficiency_slope, 0, 1},
    {"isentropic_efficiency", &HeatPumpParameters::isentropic_efficiency, 0.01, 1},
    {"isentropic_efficiency_best_ratio", &HeatPumpParameters::isentropic_efficiency_best_ratio, 1, 20},
    {"isentropic_efficiency_falloff", &HeatPumpParameters::isentropic_efficiency_falloff, 0, 10},
    {"motor_efficiency", &HeatPumpParameters::motor_efficiency, 0.01, 1},
    {"max_condensing_C", &HeatPumpParameters::max_condensing_C, -20, 90},
    {"min_evaporating_C", &HeatPumpParameters::min_evaporating_C, -40, 40},
    {"min_lift_K", &HeatPumpParameters::min_lift_K, 0.1, 100},
};
inline constexpr Field<ControlParameters> kControlFields[] = {
    {"cabin_kp_per_K", &ControlParameters::cabin_kp_per_K, 0, 100},
    {"cabin_ti_s", &ControlParameters::cabin_ti_s, 1e-3, 1e6},
    {"battery_kp_per_K", &ControlParameters::battery_kp_per_K, 0, 100},
    {"battery_ti_s", &ControlParameters::battery_ti_s, 1e-3, 1e6},
    {"battery_heat_supply_C", &ControlParameters::battery_heat_supply_C, -50, 120},
    {"battery_cool_supply_C", &ControlParameters::battery_cool_supply_C, -50, 120},
    {"heater_kp_per_K", &ControlParameters::heater_kp_per_K, 0, 100},
    {"heater_ti_s", &ControlParameters::heater_ti_s, 1e-3, 1e6},
    {"sample_s", &ControlParameters::sample_s, 1e-3, 3600},
    {"hysteresis_K", &ControlParameters::hysteresis_K, 0, 100},
    {"min_dwell_s", &ControlParameters::min_dwell_s, 0, 1e6},
};
inline constexpr Field<ChargingParameters> kChargingFields[] = {
    {"power_kW", &ChargingParameters::power_kW, 0, 1e4},         {"start_soc", &ChargingParameters::start_soc, 0, 1},
    {"taper_soc", &ChargingParameters::taper_soc, 0, 1},         {"end_soc", &ChargingParameters::end_soc, 0, 1},
    {"end_power_kW", &ChargingParameters::end_power_kW, 0, 1e4},
};
inline constexpr Field<SimulationParameters> kSolverFields[] = {
    {"relative_tolerance", &SimulationParameters::relative_tolerance, 1e-12, 0.1},
    {"absolute_tolerance_K", &SimulationParameters::absolute_tolerance_K, 1e-12, 10},
};
// What the hydraulic model can run (docs/method.md#hydraulics): every group
// component must carry at least the verifier's 0.1 L/min. On the default
// project a head of 0.1 kPa already starves components of some
// architectures (0.3 kPa does not) and a shut-off flow of 0.5 L/min does
// (1 L/min does not); the bounds keep a margin over both.
inline constexpr double kMinVerifiedFlow_Lpm = 0.1;
inline constexpr double kMinPumpHead_kPa = 1;
inline constexpr double kMinPumpMaxFlow_Lpm = 5;
inline constexpr Field<PumpSpec> kPumpFields[] = {
    {"head_kPa", &PumpSpec::head_kPa, kMinPumpHead_kPa, 1e4},
    {"max_flow_Lpm", &PumpSpec::max_flow_Lpm, kMinPumpMaxFlow_Lpm, 1e4},
    {"efficiency", &PumpSpec::efficiency, 1e-3, 1},
};
// Temperatures of a test: from an arctic cold soak to a desert heat soak
// (the drivetrain may start hot after a tow).
inline constexpr Field<Scenario> kScenarioFields[] = {
    {"duration_s", &Scenario::duration_s, 1, 1e7, true},
    {"ambient_C", &Scenario::ambient_C, -60, 70, true},
    {"cabin0_C", &Scenario::cabin0_C, -60, 90, true},
    {"battery0_C", &Scenario::battery0_C, -60, 90, true},
    {"drivetrain0_C", &Scenario::drivetrain0_C, -60, 200, true},
    {"cabin_setpoint_C", &Scenario::cabinSetpoint_C, 0, 40},
    {"solar_W", &Scenario::solar_W, 0, 1e4},
    {"weight", &Scenario::weight, 0, 1e6},
};
inline constexpr Field<StudySettings> kStudyFields[] = {
    {"time_limit_s", &StudySettings::timeLimit_s, 0, 1e7},
};

// Relative spreads of the robust front (docs/method.md#robust-front); a
// spread must lie in [0, 1) so that every perturbed value stays positive.
inline constexpr Field<ParameterSpreads> kSpreadFields[] = {
    {"ua", &ParameterSpreads::ua, 0, 1},
    {"mass", &ParameterSpreads::mass, 0, 1},
    {"heat_capacity", &ParameterSpreads::heat_capacity, 0, 1},
    {"pump_head", &ParameterSpreads::pump_head, 0, 1},
    {"heat_pump_efficiency", &ParameterSpreads::heat_pump_efficiency, 0, 1},
};
inline constexpr int kMaxUncertaintySamples = 100000;

// The "tuning" section (docs/method.md#tuning). A pump's head fraction is
// (speed / rated speed)^2 by the affinity laws: at most 1, the rated curve;
// below 0.1 (a third of the speed) the laws are no model of a real pump.
inline constexpr const char* kTuningKeys[] = {"enabled", "budget", "ranks_beyond_front", "quantities"};
inline constexpr const char* kTunableKeys[] = {"quantity", "mode", "pump", "lower", "upper", "nominal"};
inline constexpr double kMinPumpHeadFraction = 0.1;
inline constexpr double kMaxPumpHeadFraction = 1.0;
inline constexpr int kMaxTuningBudget = 1000;
inline constexpr int kMaxTuningRanks = 1000;

// Mode condition bands (degC).
inline constexpr double kBandMin_C = -273.15;
inline constexpr double kBandMax_C = 1000;

// The metric keys a brush may name: those of StudyMetrics (core/study, a
// layer above the model), which a test keeps equal to this list.
inline constexpr const char* kBrushMetricKeys[] = {"complexity_factor",
                                                   "multiway_factor",
                                                   "valves",
                                                   "t_junctions",
                                                   "cross_junctions",
                                                   "lines",
                                                   "objective",
                                                   "weighted_energy",
                                                   "weighted_t_heat",
                                                   "weighted_battery_rise",
                                                   "weighted_coolant_waste",
                                                   "seasonal_cop",
                                                   "weighted_cabin_heat",
                                                   "weighted_battery_heat",
                                                   "weighted_cabin_deficit",
                                                   "weighted_battery_deficit",
                                                   "weighted_drivetrain_deficit"};

// The "objective" section (docs/method.md#objective) and its terms.
inline constexpr const char* kObjectiveKeys[] = {"preset", "terms", "scenarios"};
inline constexpr const char* kObjectiveTermKeys[] = {"metric", "weight", "reference"};
// The scenario quantities a term may name: those of ScenarioQuantities with
// the same better direction in every scenario (core/study, a layer above the
// model), which a test keeps equal to this list.
inline constexpr const char* kObjectiveMetricKeys[] = {"energy_kWh",
                                                       "t_heat_s",
                                                       "mean_cop",
                                                       "compressor_energy_kWh",
                                                       "pump_energy_kWh",
                                                       "cabin_reached",
                                                       "cabin_reach_time_s",
                                                       "cabin_deficit_Kh",
                                                       "cabin_final_distance_K",
                                                       "battery_reached",
                                                       "battery_reach_time_s",
                                                       "battery_deficit_Kh",
                                                       "battery_final_distance_K",
                                                       "drivetrain_reached",
                                                       "drivetrain_reach_time_s",
                                                       "drivetrain_deficit_Kh",
                                                       "drivetrain_final_distance_K"};
inline constexpr double kMaxObjectiveWeight = 1e6;

inline constexpr int kMaxModeNumber = 1000000;
inline constexpr int kMaxSequences = 100000000;
inline constexpr int kMaxThreads = 1024;
inline constexpr std::size_t kMaxIdLength = 32;

}  // namespace tmsarch::schema
