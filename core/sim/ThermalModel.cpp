#include "core/sim/ThermalModel.h"

#include <algorithm>
#include <cmath>

#include "core/model/ComponentKinds.h"
#include "core/sim/VehicleModel.h"
#include "core/sim/devices/Battery.h"
#include "core/sim/devices/Cabin.h"
#include "core/sim/devices/Drivetrain.h"
#include "core/sim/devices/HeatPump.h"
#include "core/sim/devices/HeatSource.h"
#include "core/sim/devices/Heater.h"
#include "core/sim/devices/PumpWork.h"
#include "core/sim/devices/Radiator.h"

namespace tmsarch {

ThermalModel::ThermalModel(const Project& project, const PlantNetwork& plant, const Scenario& scenario,
                           const DriveCycle& cycle)
    : project_(project), plant_(plant), scenario_(scenario), cycle_(cycle), coolant_(project, plant) {
  const auto& par = project.parameters;
  for (int c = 0; c < coolant_.cellCount(); ++c) states_.add({coolant_.cellName(c), coolant_.cellCapacity(c), 0, 0});

  // Evaluation order: the heat pump and the heaters add their electric load
  // to the report before the packs compute their current from it.
  std::vector<HeatPump::Exchanger> condensers, chillers;
  double totalCapacity_kWh = 0;
  int drivetrainCount = 0;
  for (const Component& comp : project.components) {
    if (comp.kind == ComponentKind::Battery) totalCapacity_kWh += comp.param("capacity_kWh");
    drivetrainCount += comp.kind == ComponentKind::Drivetrain;
  }
  for (std::size_t c = 0; c < project.components.size(); ++c) {
    const Component& comp = project.components[c];
    const int element = coolant_.elementOfComponent(static_cast<int>(c));
    if (element < 0) continue;
    if (comp.kind == ComponentKind::Condenser) condensers.push_back({element, comp.param("refrigerant_ua_W_per_K")});
    if (comp.kind == ComponentKind::Chiller) chillers.push_back({element, comp.param("refrigerant_ua_W_per_K")});
  }
  auto hp = std::make_unique<HeatPump>(par.heatPump, condensers, chillers, coolant_);
  heatPump_ = hp.get();
  devices_.push_back(std::move(hp));
  auto pumps = std::make_unique<PumpWork>(project, plant, coolant_);
  pumps_ = pumps.get();
  devices_.push_back(std::move(pumps));

  for (std::size_t c = 0; c < project.components.size(); ++c) {
    const Component& comp = project.components[c];
    const int ci = static_cast<int>(c);
    const int element = coolant_.elementOfComponent(ci);
    switch (comp.kind) {
      case ComponentKind::Heater: {
        auto h =
            std::make_unique<Heater>(comp.param("power_W"), comp.param("outlet_setpoint_C"), coolant_, ci, element);
        heaters_.push_back(h.get());
        devices_.push_back(std::move(h));
        break;
      }
      case ComponentKind::Drivetrain: {
        auto d = std::make_unique<Drivetrain>(Drivetrain::Parameters::of(comp), 1.0 / drivetrainCount, coolant_,
                                              element, scenario.drivetrain0_C, states_);
        drivetrains_.push_back(d.get());
        devices_.push_back(std::move(d));
        break;
      }
      case ComponentKind::CabinHx: {
        auto cab = std::make_unique<Cabin>(Cabin::Parameters::of(comp, par.vehicle.air_density_kg_per_m3), coolant_,
                                           element, scenario.cabin0_C, states_);
        if (!cabin_) cabin_ = cab.get();
        devices_.push_back(std::move(cab));
        break;
      }
      case ComponentKind::Radiator: {
        auto r = std::make_unique<Radiator>(Radiator::Parameters::of(comp), par.vehicle.air_density_kg_per_m3, coolant_,
                                            ci, element);
        radiators_.push_back(r.get());
        fanPower_W_.push_back(comp.param("fan_W"));
        devices_.push_back(std::move(r));
        break;
      }
      case ComponentKind::HeatSource:
        devices_.push_back(std::make_unique<HeatSource>(comp.param("heat_W"), comp.param("thermal_mass_J_per_K"),
                                                        comp.param("ua_W_per_K"), coolant_, element, scenario.ambient_C,
                                                        states_));
        break;
      default: break;
    }
  }
  // A scenario that holds a charging mode starts where charging starts;
  // every other one with a pack charged to where charging ends.
  const int heldMode = scenario.kind == Scenario::Kind::Fixed ? project.modeIndex(scenario.mode) : -1;
  const bool charges = heldMode >= 0 && project.modes[heldMode].conditions.vehicle == VehicleState::Charging;
  const double initialSoc = charges ? par.charging.start_soc : par.charging.end_soc;
  for (const Component& comp : project.components) {
    if (comp.kind != ComponentKind::Battery) continue;
    const int element = coolant_.elementOfComponent(project.componentIndex(comp.id));
    const double share = totalCapacity_kWh > 0 ? comp.param("capacity_kWh") / totalCapacity_kWh : 1.0;
    auto b = std::make_unique<Battery>(Battery::Parameters::of(comp), share, par.charging, coolant_, element,
                                       scenario.battery0_C, initialSoc, states_);
    batteries_.push_back(b.get());
    devices_.push_back(std::move(b));
  }
  scale_.resize(states_.size());
  for (int i = 0; i < states_.size(); ++i) {
    const double c = states_.lumps()[i].capacity_J_per_K;
    scale_[i] = c > 0 ? c : 1.0;
  }
  heat_.assign(states_.size(), 0.0);
}

ThermalModel::~ThermalModel() = default;

std::vector<double> ThermalModel::initialState() const {
  std::vector<double> y(states_.size(), scenario_.ambient_C);
  auto componentStart = [&](int c) {
    switch (project_.components[c].kind) {
      case ComponentKind::Battery: return scenario_.battery0_C;
      case ComponentKind::Drivetrain: return scenario_.drivetrain0_C;
      case ComponentKind::CabinHx: return scenario_.cabin0_C;
      default: return scenario_.ambient_C;
    }
  };
  // Coolant starts at the temperature of the component it is in, lines at ambient.
  for (int e = 0; e < coolant_.elementCount(); ++e) {
    const auto& el = plant_.elements[e];
    if (el.kind == ElementKind::Component || el.kind == ElementKind::Pump)
      for (int k = 0; k < coolant_.cellsOf(e); ++k) y[coolant_.firstCell(e) + k] = componentStart(el.component);
  }
  for (int i = coolant_.cellCount(); i < states_.size(); ++i) y[i] = states_.lumps()[i].initial;
  return y;
}

// A heavy lump (the pack: ~0.8 MJ/K) would hold kilojoules of integration
// error at the temperature tolerance alone; no lump may hold more than
// kEnergyTolerance_J, so that the energy audit sees the model, not the
// solver's tolerance.
std::vector<double> ThermalModel::absoluteTolerances(double temperatureTolerance) const {
  constexpr double kEnergyTolerance_J = 5.0;
  std::vector<double> tol(states_.size(), temperatureTolerance);
  for (int i = 0; i < states_.size(); ++i) {
    const LumpSpec& lump = states_.lumps()[i];
    if (lump.absoluteTolerance > 0)
      tol[i] = lump.absoluteTolerance;
    else if (lump.capacity_J_per_K > 0)
      tol[i] = std::min(temperatureTolerance, kEnergyTolerance_J / lump.capacity_J_per_K);
  }
  return tol;
}

void ThermalModel::setMode(int plantModeIndex, const HydraulicSolution& hydraulics) {
  const PlantMode& pm = plant_.modes.at(plantModeIndex);
  const int mi = project_.modeIndex(pm.mode);
  const ModeConditions conditions = mi >= 0 ? project_.modes[mi].conditions : ModeConditions{};
  cabinOn_ = conditions.cabin != CabinNeed::Off;
  driving_ = conditions.vehicle == VehicleState::Driving;
  charging_ = conditions.vehicle == VehicleState::Charging;
  coolant_.setMode(hydraulics);
  pumps_->setHydraulics(hydraulics);
  for (auto& d : devices_) d->setMode(conditions, pm);
  fanPower_ = 0;
  for (std::size_t r = 0; r < radiators_.size(); ++r)
    if (radiators_[r]->fanOn()) fanPower_ += fanPower_W_[r];
  for (Battery* b : batteries_) b->setElectricColumns(heatPump_->inputCells());
}

void ThermalModel::setCompressorDemand(double demand) {
  heatPump_->setDemand(std::clamp(demand, 0.0, 1.0));
}

bool ThermalModel::compressorAvailable() const {
  return heatPump_->available();
}

bool ThermalModel::hasBatteryFlow() const {
  for (int c = 0; c < static_cast<int>(project_.components.size()); ++c) {
    if (project_.components[c].kind != ComponentKind::Battery) continue;
    const int e = coolant_.elementOfComponent(c);
    if (e >= 0 && coolant_.flowing(e)) return true;
  }
  return false;
}

DeviceInputs ThermalModel::inputsAt(double t) const {
  DeviceInputs in;
  in.t = t;
  in.driving = driving_;
  in.charging = charging_;
  in.cabinOn = cabinOn_;
  in.ambient_C = scenario_.ambient_C;
  in.solar_W = scenario_.solar_W;
  in.speed_mps = driving_ ? cycle_.speedAt(t) : 0.0;
  constexpr double kBeforeEnd_s = 1e-9;
  if (driving_)
    in.load = vehicleLoad(project_.parameters.vehicle, in.speed_mps,
                          cycle_.accelerationAt(std::min(t, intervalEnd_ - kBeforeEnd_s)));
  return in;
}

void ThermalModel::evaluate(double t, const double* y, double* heat, ThermalOutputs& out) const {
  std::fill(heat, heat + states_.size(), 0.0);
  coolant_.mixJunctions(y);
  out.boundary.fill(0.0);
  out.boundary[static_cast<int>(BoundaryChannel::LineAmbient)] = -coolant_.addTransport(y, scenario_.ambient_C, heat);
  const DeviceInputs in = inputsAt(t);
  out.devices = DeviceReport{};
  out.pump_W = pumps_->electric_W();
  out.fan_W = fanPower_;
  out.devices.electric_W = project_.parameters.vehicle.aux_load_W + out.pump_W + out.fan_W;
  DeviceOutputs dout{heat, &out.boundary, &out.devices};
  for (const auto& d : devices_) d->evaluate(y, in, dout);
  out.speed_kmh = in.speed_mps * 3.6;
}

void ThermalModel::rhs(double t, const double* y, double* ydot, double* quad) const {
  ThermalOutputs out;
  evaluate(t, y, heat_.data(), out);
  for (int i = 0; i < states_.size(); ++i) ydot[i] = heat_[i] / scale_[i];
  if (quad) {
    double net = 0, moved = 0;
    for (double b : out.boundary) {
      net += b;
      moved += std::abs(b);
    }
    quad[kNetBoundary] = net;
    quad[kMoved] = moved;
  }
}

ThermalOutputs ThermalModel::outputs(double t, const double* y) const {
  ThermalOutputs out;
  evaluate(t, y, heat_.data(), out);
  out.cabin_C = cabin_ ? y[cabin_->airState()] : scenario_.ambient_C;
  double dtMax = -1e300;
  for (const Drivetrain* d : drivetrains_) dtMax = std::max({dtMax, y[d->motorState()], y[d->controllerState()]});
  out.drivetrainMax_C = drivetrains_.empty() ? scenario_.ambient_C : dtMax;
  double supplyWeight = 0;
  for (const Battery* b : batteries_) {
    out.battery_C += b->share() * y[b->temperatureState()];
    out.soc += b->share() * y[b->socState()];
  }
  for (int c = 0; c < static_cast<int>(project_.components.size()); ++c) {
    if (project_.components[c].kind != ComponentKind::Battery) continue;
    const int e = coolant_.elementOfComponent(c);
    if (e < 0 || !coolant_.flowing(e)) continue;
    const double w = coolant_.capacityRate_W_per_K(e);
    out.batterySupply_C += w * coolant_.inflowTemperature(e, y);
    supplyWeight += w;
  }
  out.batterySupply_C = supplyWeight > 0 ? out.batterySupply_C / supplyWeight : out.battery_C;
  return out;
}

double ThermalModel::storedEnergy_J(const double* y) const {
  double e = 0;
  for (int i = 0; i < states_.size(); ++i) e += states_.lumps()[i].capacity_J_per_K * y[i];
  return e;
}

SparsityPattern ThermalModel::sparsity() const {
  SparsityBuilder b(states_.size());
  coolant_.declareDependencies(b);
  for (const auto& d : devices_) d->declareDependencies(b);
  return b.pattern();
}

}  // namespace tmsarch
