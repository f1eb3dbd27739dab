#include "core/model/ComponentKinds.h"

#include <array>
#include <stdexcept>

namespace tmsarch {
namespace {

// Defaults: resources/calibration.md (a full-size 4WD electric pickup).
// Every kind starts with the hydraulic trio: coolant volume and the nominal
// pressure drop at a nominal flow, from which the loss coefficient follows.
constexpr std::array kCondenser{
    ParameterSpec{"coolant_volume_L", 0.5, 1e-3, 100, "coolant held in the component"},
    ParameterSpec{"dp_nominal_kPa", 8.0, 1e-3, 1000, "pressure drop at the nominal flow"},
    ParameterSpec{"flow_nominal_Lpm", 20.0, 1e-3, 1000, "flow at which dp_nominal_kPa is measured"},
    ParameterSpec{"refrigerant_ua_W_per_K", 900.0, 0, 1e5, "UA between the refrigerant and the coolant"},
};
constexpr std::array kChiller = kCondenser;
constexpr std::array kCabinHx{
    ParameterSpec{"coolant_volume_L", 0.5, 1e-3, 100, "coolant held in the heater core"},
    ParameterSpec{"dp_nominal_kPa", 8.0, 1e-3, 1000, "pressure drop at the nominal flow"},
    ParameterSpec{"flow_nominal_Lpm", 20.0, 1e-3, 1000, "flow at which dp_nominal_kPa is measured"},
    ParameterSpec{"hx_ua_W_per_K", 300.0, 0, 1e5, "coolant-to-air UA of the heater core / cooler"},
    ParameterSpec{"blower_kg_per_s", 0.15, 1e-4, 10, "blower air mass flow through the exchanger"},
    ParameterSpec{"fresh_air_share", 0.3, 0, 1, "share of the blower flow taken from outside"},
    ParameterSpec{"air_volume_m3", 3.8, 0.1, 100, "cabin air volume"},
    ParameterSpec{"interior_J_per_K", 200e3, 1, 1e8, "heat capacity of seats, trim and dashboard"},
    ParameterSpec{"air_interior_W_per_K", 150.0, 0, 1e5, "convective conductance between cabin air and interior"},
    ParameterSpec{"shell_J_per_K", 150e3, 1, 1e8, "heat capacity of the body shell and glass around the cabin"},
    ParameterSpec{"air_shell_W_per_K", 150.0, 0, 1e5, "convective conductance between cabin air and body shell"},
    ParameterSpec{"envelope_ua_W_per_K", 90.0, 0, 1e4, "body shell to ambient UA at standstill"},
    ParameterSpec{"envelope_ua_per_kmh", 1.5, 0, 1e3, "rise of the shell-to-ambient UA per km/h"},
    ParameterSpec{"occupant_W", 100.0, 0, 1e4, "occupant heat load"},
};
constexpr std::array kBattery{
    ParameterSpec{"coolant_volume_L", 4.0, 1e-3, 100, "coolant held in the cold plate"},
    ParameterSpec{"dp_nominal_kPa", 20.0, 1e-3, 1000, "pressure drop at the nominal flow"},
    ParameterSpec{"flow_nominal_Lpm", 20.0, 1e-3, 1000, "flow at which dp_nominal_kPa is measured"},
    ParameterSpec{"capacity_kWh", 131.0, 1e-3, 1e4, "energy capacity"},
    ParameterSpec{"voltage_V", 400.0, 1, 2000, "nominal pack voltage"},
    ParameterSpec{"r25_mOhm", 25.0, 0, 1e4, "internal resistance at 25 degC"},
    ParameterSpec{"beta_K", 3600.0, 0, 1e5, "Arrhenius temperature coefficient of the resistance"},
    ParameterSpec{"pack_mass_kg", 816.0, 1, 1e5, "mass of the pack"},
    ParameterSpec{"specific_heat_J_per_kgK", 950.0, 1, 1e4, "mean specific heat of the pack"},
    ParameterSpec{"plate_ua_W_per_K", 1000.0, 0, 1e5, "cold plate UA between pack and coolant"},
    ParameterSpec{"ambient_ua_W_per_K", 40.0, 0, 1e4, "pack enclosure to ambient UA"},
};
constexpr std::array kDrivetrain{
    ParameterSpec{"coolant_volume_L", 2.0, 1e-3, 100, "coolant held in the jackets"},
    ParameterSpec{"dp_nominal_kPa", 15.0, 1e-3, 1000, "pressure drop at the nominal flow"},
    ParameterSpec{"flow_nominal_Lpm", 20.0, 1e-3, 1000, "flow at which dp_nominal_kPa is measured"},
    ParameterSpec{"motor_J_per_K", 80e3, 1, 1e9, "heat capacity of motors and gearbox"},
    ParameterSpec{"motor_loss_share", 0.7, 0, 1, "share of drivetrain losses in the motor lump"},
    ParameterSpec{"motor_ua_W_per_K", 250.0, 0, 1e5, "motor lump to coolant UA"},
    ParameterSpec{"motor_ambient_ua_W_per_K", 10.0, 0, 1e4, "motor lump to ambient UA"},
    ParameterSpec{"controller_J_per_K", 20e3, 1, 1e9, "heat capacity of the motor controller"},
    ParameterSpec{"controller_loss_share", 0.3, 0, 1, "share of drivetrain losses in the controller lump"},
    ParameterSpec{"controller_ua_W_per_K", 100.0, 0, 1e5, "controller lump to coolant UA"},
    ParameterSpec{"controller_ambient_ua_W_per_K", 5.0, 0, 1e4, "controller lump to ambient UA"},
};
constexpr std::array kRadiator{
    ParameterSpec{"coolant_volume_L", 2.0, 1e-3, 100, "coolant held in the radiator"},
    ParameterSpec{"dp_nominal_kPa", 10.0, 1e-3, 1000, "pressure drop at the nominal flow"},
    ParameterSpec{"flow_nominal_Lpm", 30.0, 1e-3, 1000, "flow at which dp_nominal_kPa is measured"},
    ParameterSpec{"ua_nominal_W_per_K", 400.0, 0, 1e5, "UA at the nominal air flow"},
    ParameterSpec{"air_nominal_kg_per_s", 0.8, 1e-3, 100, "air flow at which ua_nominal_W_per_K holds"},
    ParameterSpec{"ua_air_exponent", 0.5, 0, 1, "UA scales with (air flow / nominal)^exponent"},
    ParameterSpec{"fan_air_kg_per_s", 0.8, 0, 100, "air flow of the fan at standstill"},
    ParameterSpec{"ram_area_m2", 0.09, 0, 10,
                  "effective front-end area for ram air (ram air flow = density x area x speed)"},
    ParameterSpec{"fan_W", 300.0, 0, 1e4, "fan electric power while the radiator is active"},
};
constexpr std::array kHeater{
    ParameterSpec{"coolant_volume_L", 0.5, 1e-3, 100, "coolant held in the heater"},
    ParameterSpec{"dp_nominal_kPa", 8.0, 1e-3, 1000, "pressure drop at the nominal flow"},
    ParameterSpec{"flow_nominal_Lpm", 20.0, 1e-3, 1000, "flow at which dp_nominal_kPa is measured"},
    ParameterSpec{"power_W", 5000.0, 0, 1e5, "rated electric heating power"},
    ParameterSpec{"outlet_setpoint_C", 60.0, -40, 120, "coolant outlet temperature its controller holds"},
};
constexpr std::array kHeatSource{
    ParameterSpec{"coolant_volume_L", 0.5, 1e-3, 100, "coolant held in the jacket"},
    ParameterSpec{"dp_nominal_kPa", 8.0, 1e-3, 1000, "pressure drop at the nominal flow"},
    ParameterSpec{"flow_nominal_Lpm", 20.0, 1e-3, 1000, "flow at which dp_nominal_kPa is measured"},
    ParameterSpec{"heat_W", 500.0, 0, 1e6, "heat rejected while the vehicle drives or charges"},
    ParameterSpec{"thermal_mass_J_per_K", 10e3, 1, 1e9, "heat capacity of the device"},
    ParameterSpec{"ua_W_per_K", 100.0, 0, 1e5, "device to coolant UA"},
};

constexpr std::array kKinds{ComponentKind::Condenser, ComponentKind::Chiller,    ComponentKind::CabinHx,
                            ComponentKind::Battery,   ComponentKind::Drivetrain, ComponentKind::Radiator,
                            ComponentKind::Heater,    ComponentKind::HeatSource};

}  // namespace

std::string_view kindName(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::Condenser: return "condenser";
    case ComponentKind::Chiller: return "chiller";
    case ComponentKind::CabinHx: return "cabin_hx";
    case ComponentKind::Battery: return "battery";
    case ComponentKind::Drivetrain: return "drivetrain";
    case ComponentKind::Radiator: return "radiator";
    case ComponentKind::Heater: return "heater";
    case ComponentKind::HeatSource: return "heat_source";
  }
  return "?";
}

std::optional<ComponentKind> kindFromName(std::string_view name) {
  for (ComponentKind k : kKinds)
    if (kindName(k) == name) return k;
  return std::nullopt;
}

std::span<const ComponentKind> allKinds() {
  return kKinds;
}

std::span<const ParameterSpec> kindParameters(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::Condenser: return kCondenser;
    case ComponentKind::Chiller: return kChiller;
    case ComponentKind::CabinHx: return kCabinHx;
    case ComponentKind::Battery: return kBattery;
    case ComponentKind::Drivetrain: return kDrivetrain;
    case ComponentKind::Radiator: return kRadiator;
    case ComponentKind::Heater: return kHeater;
    case ComponentKind::HeatSource: return kHeatSource;
  }
  return {};
}

const ParameterSpec* findKindParameter(ComponentKind kind, std::string_view name) {
  for (const auto& p : kindParameters(kind))
    if (p.name == name) return &p;
  return nullptr;
}

std::string_view pumpSideName(PumpSide side) {
  return side == PumpSide::Inlet ? "inlet" : "outlet";
}

std::optional<PumpSide> pumpSideFromName(std::string_view name) {
  if (name == "inlet") return PumpSide::Inlet;
  if (name == "outlet") return PumpSide::Outlet;
  return std::nullopt;
}

double Component::param(const std::string& name) const {
  if (auto it = params.find(name); it != params.end()) return it->second;
  if (const auto* spec = findKindParameter(kind, name)) return spec->defaultValue;
  throw std::out_of_range("component kind " + std::string(kindName(kind)) + " has no parameter " + name);
}

}  // namespace tmsarch
