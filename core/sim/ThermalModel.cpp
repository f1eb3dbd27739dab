#include "sim/ThermalModel.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/ComponentKinds.h"
#include "sim/VehicleModel.h"

namespace tmsarch {
namespace {

constexpr double kKelvin = 273.15;
constexpr double kAirCp = 1005.0;  // J/(kg K)
// Flows below this are stagnant (6e-5 L/min): the hydraulic solve leaves
// ~1e-17 m3/s in dead ends.
constexpr double kStagnantFlow = 1e-9;
// Valves, pumps and zero-length connectors hold the coolant of 10 cm of bore.
constexpr double kFittingLength_m = 0.1;
// Convective conductance between cabin air and the interior mass; see
// resources/calibration.md.
constexpr double kInteriorToAir_W_per_K = 150.0;
constexpr double kReferenceSpeed_mps = 120.0 / 3.6;

double counterflowEffectiveness(double ntu, double cr) {
  if (std::abs(1.0 - cr) < 1e-9) return ntu / (1.0 + ntu);
  const double x = std::exp(-ntu * (1.0 - cr));
  return (1.0 - x) / (1.0 - cr * x);
}

// Heat from a lumped mass or ambient (infinite capacity) into coolant with
// capacity rate c passing it: epsilon-NTU on the inflow; a stagnant element
// exchanges with its own temperature at the full UA.
double exchange(double ua, double c, bool flowing, double tSource, double tIn, double tElement) {
  if (!flowing) return ua * (tSource - tElement);
  return (1.0 - std::exp(-ua / c)) * c * (tSource - tIn);
}

}  // namespace

ThermalModel::DeviceParameters ThermalModel::readParameters(const Component& c) {
  DeviceParameters p;
  auto read = [&](const char* name, double* value) {
    if (findKindParameter(c.kind, name)) *value = c.param(name);
  };
  read("voltage_V", &p.voltage_V);
  read("r25_mOhm", &p.r25_mOhm);
  read("beta_K", &p.beta_K);
  read("plate_ua_W_per_K", &p.plate_ua_W_per_K);
  read("motor_ua_W_per_K", &p.motor_ua_W_per_K);
  read("controller_ua_W_per_K", &p.controller_ua_W_per_K);
  read("motor_loss_share", &p.motor_loss_share);
  read("controller_loss_share", &p.controller_loss_share);
  read("blower_kg_per_s", &p.blower_kg_per_s);
  read("fresh_air_share", &p.fresh_air_share);
  read("hx_ua_W_per_K", &p.hx_ua_W_per_K);
  read("envelope_ua_W_per_K", &p.envelope_ua_W_per_K);
  read("envelope_ua_per_kmh", &p.envelope_ua_per_kmh);
  read("occupant_W", &p.occupant_W);
  read("ua_120kmh_W_per_K", &p.ua_120kmh_W_per_K);
  read("ua_standstill_W_per_K", &p.ua_standstill_W_per_K);
  read("power_W", &p.power_W);
  read("heat_W", &p.heat_W);
  read("ua_W_per_K", &p.ua_W_per_K);
  return p;
}

ThermalModel::ThermalModel(const Project& project, const PlantNetwork& plant, const Scenario& scenario,
                           const DriveCycle& cycle)
    : project_(project),
      plant_(plant),
      scenario_(scenario),
      cycle_(cycle),
      rhoCp_(project.parameters.coolant.density_kg_per_m3 * project.parameters.coolant.cp_J_per_kgK) {
  const auto& par = project.parameters;
  const double bore = par.lines.bore_mm * 1e-3;
  const double area = std::numbers::pi * bore * bore / 4.0;
  const int lineCells = std::max(1, par.lines.cells);
  const std::size_t ne = plant.elements.size();
  cellStart_.resize(ne);
  cellCount_.resize(ne);
  std::vector<int> elementOfComponent(project.components.size(), -1);
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& el = plant.elements[e];
    const int cells = el.kind == ElementKind::Line ? lineCells : 1;
    cellStart_[e] = stateCount_;
    cellCount_[e] = cells;
    stateCount_ += cells;
    double volume = area * kFittingLength_m;
    double loss = 0;
    switch (el.kind) {
      case ElementKind::Component:
        volume = project.components.at(el.component).param("coolant_volume_L") * 1e-3;
        elementOfComponent[el.component] = static_cast<int>(e);
        break;
      case ElementKind::Line:
        volume = area * std::max(el.length_m, kFittingLength_m);
        loss = par.lines.loss_ua_W_per_K;
        break;
      case ElementKind::Connector: volume = area * std::max(el.length_m, kFittingLength_m); break;
      case ElementKind::Valve:
      case ElementKind::Pump: break;
    }
    for (int k = 0; k < cells; ++k) {
      capacity_.push_back(rhoCp_ * volume / cells);
      lossUa_.push_back(loss / cells);
    }
  }
  lossUa_.resize(stateCount_);
  const double airCapacity = par.vehicle.air_density_kg_per_m3 * kAirCp;
  for (std::size_t c = 0; c < project.components.size(); ++c) {
    const Component& comp = project.components[c];
    Device d{comp.kind, static_cast<int>(c), elementOfComponent[c], -1, readParameters(comp)};
    switch (comp.kind) {
      case ComponentKind::Battery:
        d.state = stateCount_++;
        capacity_.push_back(comp.param("thermal_mass_J_per_K"));
        totalBatteryCapacity_ += comp.param("capacity_kWh");
        break;
      case ComponentKind::Drivetrain:
        d.state = stateCount_;
        stateCount_ += 2;
        capacity_.push_back(comp.param("motor_J_per_K"));
        capacity_.push_back(comp.param("controller_J_per_K"));
        break;
      case ComponentKind::CabinHx:
        d.state = stateCount_;
        stateCount_ += 2;
        capacity_.push_back(comp.param("air_volume_m3") * airCapacity);
        capacity_.push_back(comp.param("interior_J_per_K"));
        break;
      case ComponentKind::HeatSource:
        d.state = stateCount_++;
        capacity_.push_back(comp.param("thermal_mass_J_per_K"));
        break;
      default: break;
    }
    devices_.push_back(d);
  }
  for (Device& d : devices_) {
    if (d.kind == ComponentKind::Battery && totalBatteryCapacity_ > 0)
      d.p.capacityShare = project.components[d.component].param("capacity_kWh") / totalBatteryCapacity_;
    drivetrains_ += d.kind == ComponentKind::Drivetrain;
  }
  lossUa_.resize(stateCount_, 0.0);
  heat_.assign(stateCount_, 0.0);
  nodeT_.assign(plant.nodes.size(), 0.0);
  mixing_.assign(plant.nodes.size(), {});
  flow_.assign(ne, 0.0);
  flowing_.assign(ne, false);
  upstreamNode_.assign(ne, -1);
  inletCell_.assign(ne, -1);
  outletCell_.assign(ne, -1);
  inActiveGroup_.assign(project.components.size(), false);
}

std::vector<double> ThermalModel::initialState() const {
  std::vector<double> y(stateCount_, scenario_.ambient_C);
  auto componentStart = [&](int c) {
    switch (project_.components[c].kind) {
      case ComponentKind::Battery: return scenario_.battery0_C;
      case ComponentKind::Drivetrain: return scenario_.drivetrain0_C;
      case ComponentKind::CabinHx: return scenario_.cabin0_C;
      default: return scenario_.ambient_C;
    }
  };
  for (std::size_t e = 0; e < plant_.elements.size(); ++e) {
    const auto& el = plant_.elements[e];
    if (el.kind == ElementKind::Component || el.kind == ElementKind::Pump)
      for (int k = 0; k < cellCount_[e]; ++k) y[cellStart_[e] + k] = componentStart(el.component);
  }
  for (const Device& d : devices_) {
    if (d.state < 0) continue;
    switch (d.kind) {
      case ComponentKind::Battery: y[d.state] = scenario_.battery0_C; break;
      case ComponentKind::Drivetrain: y[d.state] = y[d.state + 1] = scenario_.drivetrain0_C; break;
      case ComponentKind::CabinHx: y[d.state] = y[d.state + 1] = scenario_.cabin0_C; break;
      default: break;
    }
  }
  return y;
}

void ThermalModel::setMode(int plantModeIndex, const HydraulicSolution& hydraulics) {
  const PlantMode& pm = plant_.modes.at(plantModeIndex);
  const int mi = project_.modeIndex(pm.mode);
  const ModeConditions conditions = mi >= 0 ? project_.modes[mi].conditions : ModeConditions{};
  cabinOn_ = conditions.cabin != CabinNeed::Off;
  driving_ = conditions.vehicle == VehicleState::Driving;

  const std::size_t ne = plant_.elements.size(), nn = plant_.nodes.size();
  std::vector<double> inflow(nn, 0.0), outflow(nn, 0.0);
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& el = plant_.elements[e];
    const double q = hydraulics.flow_m3_per_s.at(e);
    flow_[e] = q;
    flowing_[e] = std::abs(q) > kStagnantFlow;
    const int first = cellStart_[e], last = cellStart_[e] + cellCount_[e] - 1;
    if (flowing_[e]) {
      upstreamNode_[e] = q > 0 ? el.from : el.to;
      inletCell_[e] = q > 0 ? first : last;
      outletCell_[e] = q > 0 ? last : first;
      outflow[upstreamNode_[e]] += std::abs(q);
      inflow[q > 0 ? el.to : el.from] += std::abs(q);
    } else {
      upstreamNode_[e] = -1;
      inletCell_[e] = first;
      outletCell_[e] = last;
    }
  }
  mixing_.assign(nn, {});
  std::vector<int> stagnantDegree(nn, 0);
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& el = plant_.elements[e];
    const int first = cellStart_[e], last = cellStart_[e] + cellCount_[e] - 1;
    if (flowing_[e]) {
      const int down = flow_[e] > 0 ? el.to : el.from;
      mixing_[down].terms.emplace_back(outletCell_[e], std::abs(flow_[e]) / inflow[down]);
    } else {
      for (auto [node, cell] : {std::pair{el.from, first}, std::pair{el.to, last}}) {
        if (inflow[node] > 0) continue;
        mixing_[node].terms.emplace_back(cell, 1.0);
        ++stagnantDegree[node];
      }
    }
  }
  for (std::size_t n = 0; n < nn; ++n)
    if (inflow[n] <= 0)
      for (auto& term : mixing_[n].terms) term.second = 1.0 / stagnantDegree[n];

  deadLegs_.clear();
  for (std::size_t e = 0; e < ne; ++e) {
    if (flowing_[e]) continue;
    const auto& el = plant_.elements[e];
    const int first = cellStart_[e], last = cellStart_[e] + cellCount_[e] - 1;
    for (auto [node, cell] : {std::pair{el.from, first}, std::pair{el.to, last}}) {
      DeadLeg leg{cell, node, {}};
      if (inflow[node] > 0)
        for (std::size_t f = 0; f < ne; ++f)
          if (flowing_[f] && upstreamNode_[f] == node)
            leg.compensation.emplace_back(inletCell_[f], std::abs(flow_[f]) / outflow[node]);
      deadLegs_.push_back(std::move(leg));
    }
  }

  bool condenserFlowing = false, chillerFlowing = false;
  pumpPower_ = fanPower_ = heaterPower_ = 0;
  for (double p : hydraulics.pumpPower_W) pumpPower_ += p;
  for (const Device& d : devices_) {
    const bool flows = d.element >= 0 && flowing_[d.element];
    const bool grouped = pm.groupOfComponent.empty() ? flows
                                                     : (d.component < static_cast<int>(pm.groupOfComponent.size()) &&
                                                        pm.groupOfComponent[d.component] >= 0);
    inActiveGroup_[d.component] = grouped;
    const Component& comp = project_.components[d.component];
    if (d.kind == ComponentKind::Condenser && flows) condenserFlowing = true;
    if (d.kind == ComponentKind::Chiller && flows) chillerFlowing = true;
    if (d.kind == ComponentKind::Radiator && grouped) fanPower_ += comp.param("fan_W");
    if (d.kind == ComponentKind::Heater && grouped && flows) heaterPower_ += comp.param("power_W");
  }
  compressorAvailable_ = condenserFlowing && chillerFlowing;
}

double ThermalModel::elementTemperature(const double* y, int e) const {
  // Before the first mode is entered (the supervisor's initial pick reads
  // the outputs) no element has an outlet yet: its last cell stands in.
  const int cell = outletCell_[e] >= 0 ? outletCell_[e] : cellStart_[e] + cellCount_[e] - 1;
  return y[cell];
}

double ThermalModel::inflowTemperature(int e, const double* y, const std::vector<double>& nodeT) const {
  return flowing_[e] ? nodeT[upstreamNode_[e]] : y[cellStart_[e]];
}

void ThermalModel::mixJunctions(const double* y) const {
  for (std::size_t n = 0; n < nodeT_.size(); ++n) {
    double s = 0;
    for (const auto& [cell, w] : mixing_[n].terms) s += w * y[cell];
    nodeT_[n] = s;
  }
  std::fill(heat_.begin(), heat_.end(), 0.0);
}

void ThermalModel::rhs(double t, const double* y, double* ydot, double* quad) const {
  mixJunctions(y);
  double q[kQuadratureCount] = {0, 0, 0, 0};
  const double ambient = scenario_.ambient_C;
  for (std::size_t e = 0; e < plant_.elements.size(); ++e) {
    const int first = cellStart_[e], count = cellCount_[e];
    if (flowing_[e]) {
      const double c = rhoCp_ * std::abs(flow_[e]);
      const int step = flow_[e] > 0 ? 1 : -1;
      int cell = inletCell_[e];
      double upstream = nodeT_[upstreamNode_[e]];
      for (int k = 0; k < count; ++k, cell += step) {
        heat_[cell] += c * (upstream - y[cell]);
        upstream = y[cell];
      }
    }
    for (int k = 0; k < count; ++k) {
      const int cell = first + k;
      if (lossUa_[cell] == 0) continue;
      const double h = lossUa_[cell] * (ambient - y[cell]);
      heat_[cell] += h;
      q[kNetBoundary] += h;
      q[kMoved] += std::abs(h);
    }
  }
  const double g = project_.parameters.losses.dead_leg_W_per_K;
  for (const DeadLeg& leg : deadLegs_) {
    const double h = g * (nodeT_[leg.node] - y[leg.cell]);
    heat_[leg.cell] += h;
    for (const auto& [cell, share] : leg.compensation) heat_[cell] -= h * share;
  }
  devices(t, y, nodeT_, heat_.data(), q, nullptr);
  for (int i = 0; i < stateCount_; ++i) ydot[i] = heat_[i] / capacity_[i];
  if (quad)
    for (int i = 0; i < kQuadratureCount; ++i) quad[i] = q[i];
}

void ThermalModel::devices(double t, const double* y, const std::vector<double>& nodeT, double* heat, double* quad,
                           ThermalOutputs* out) const {
  const auto& par = project_.parameters;
  const double ambient = scenario_.ambient_C;
  const double v = driving_ ? cycle_.speedAt(t) : 0.0;
  const VehicleLoad load = driving_ ? vehicleLoad(par.vehicle, v, cycle_.accelerationAt(t)) : VehicleLoad{};
  auto boundary = [&](double w) {
    quad[kNetBoundary] += w;
    quad[kMoved] += std::abs(w);
  };

  // Heat pump (SPEC 7.3): one refrigerant cycle between the condensers and
  // the chillers of the plant.
  const double compressor = compressorAvailable_ ? std::clamp(duty_, 0.0, 1.0) * par.heatPump.max_power_W : 0.0;
  double tCondIn = 0, tEvapIn = 0;
  int condensers = 0, chillers = 0;
  for (const Device& d : devices_) {
    if (d.element < 0 || !flowing_[d.element]) continue;
    if (d.kind == ComponentKind::Condenser && condensers++ == 0) tCondIn = inflowTemperature(d.element, y, nodeT);
    if (d.kind == ComponentKind::Chiller && chillers++ == 0) tEvapIn = inflowTemperature(d.element, y, nodeT);
  }
  double cop = 0, qCond = 0, qEvap = 0;
  if (compressorAvailable_) {
    const double tCond = tCondIn + par.heatPump.condenser_approach_K;
    const double tEvap = tEvapIn - par.heatPump.evaporator_approach_K;
    const double lift = tCond - tEvap;
    cop = lift > 0 ? par.heatPump.second_law_efficiency * (tCond + kKelvin) / lift : par.heatPump.max_cop;
    cop = std::clamp(cop, 1.0, par.heatPump.max_cop);
    qCond = cop * compressor;
    qEvap = qCond - compressor;
    boundary(compressor);
    quad[kCondenser] += qCond;
    quad[kChiller] += qEvap;
  }

  const double batteryPower =
      load.batteryTraction_W + par.vehicle.aux_load_W + compressor + pumpPower_ + fanPower_ + heaterPower_;

  double batteryHeat = 0, batteryWeighted = 0, dtMax = -1e300, cabin = ambient, interior = ambient;
  bool haveCabin = false;
  for (const Device& d : devices_) {
    const DeviceParameters& dp = d.p;
    const int e = d.element;
    const int cell = e >= 0 ? cellStart_[e] : -1;
    const bool flows = e >= 0 && flowing_[e];
    const double tEl = e >= 0 ? y[cell] : ambient;
    const double tIn = e >= 0 ? inflowTemperature(e, y, nodeT) : ambient;
    const double c = flows ? rhoCp_ * std::abs(flow_[e]) : 0.0;
    double toCoolant = 0;
    switch (d.kind) {
      case ComponentKind::Battery: {
        const double tb = y[d.state];
        const double share = dp.capacityShare;
        const double current = batteryPower * share / dp.voltage_V;
        const double r = dp.r25_mOhm * 1e-3 * std::exp(dp.beta_K * (1.0 / (tb + kKelvin) - 1.0 / 298.15));
        const double joule = current * current * r;
        toCoolant = e >= 0 ? exchange(dp.plate_ua_W_per_K, c, flows, tb, tIn, tEl) : 0.0;
        heat[d.state] += joule - toCoolant;
        boundary(joule);
        batteryHeat += joule;
        batteryWeighted += tb * share;
        break;
      }
      case ComponentKind::Drivetrain: {
        const double loss = load.drivetrainLoss_W / drivetrains_;
        const double tm = y[d.state], tc = y[d.state + 1];
        const double qm = e >= 0 ? dp.motor_ua_W_per_K * (tm - tEl) : 0.0;
        const double qc = e >= 0 ? dp.controller_ua_W_per_K * (tc - tEl) : 0.0;
        heat[d.state] += loss * dp.motor_loss_share - qm;
        heat[d.state + 1] += loss * dp.controller_loss_share - qc;
        boundary(loss * (dp.motor_loss_share + dp.controller_loss_share));
        toCoolant = qm + qc;
        dtMax = std::max({dtMax, tm, tc});
        break;
      }
      case ComponentKind::CabinHx: {
        const double ta = y[d.state], ti = y[d.state + 1];
        const double blower = cabinOn_ ? dp.blower_kg_per_s : 0.0;
        const double fresh = dp.fresh_air_share;
        const double cAir = blower * kAirCp;
        const double tMix = (1.0 - fresh) * ta + fresh * ambient;
        const double ua = dp.hx_ua_W_per_K;
        double toAir = 0;
        if (cAir > 0 && e >= 0) {
          if (flows) {
            const double cMin = std::min(c, cAir), cMax = std::max(c, cAir);
            toAir = counterflowEffectiveness(ua / cMin, cMin / cMax) * cMin * (tIn - tMix);
          } else {
            toAir = (1.0 - std::exp(-ua / cAir)) * cAir * (tEl - tMix);
          }
        }
        toCoolant = -toAir;
        const double freshAir = blower * fresh * kAirCp * (ambient - ta);
        const double envelope = (dp.envelope_ua_W_per_K + dp.envelope_ua_per_kmh * v * 3.6) * (ambient - ta);
        const double occupant = driving_ && cabinOn_ ? dp.occupant_W : 0.0;
        const double solar = scenario_.solar_W;
        const double toInterior = kInteriorToAir_W_per_K * (ta - ti);
        heat[d.state] += toAir + freshAir + envelope + occupant - toInterior;
        heat[d.state + 1] += toInterior + solar;
        boundary(freshAir);
        boundary(envelope);
        boundary(occupant);
        boundary(solar);
        if (!haveCabin) {
          cabin = ta;
          interior = ti;
          haveCabin = true;
        }
        break;
      }
      case ComponentKind::Radiator: {
        const double ram = (dp.ua_120kmh_W_per_K - dp.ua_standstill_W_per_K) * v / kReferenceSpeed_mps;
        const double ua = std::max(0.0, ram) + (inActiveGroup_[d.component] ? dp.ua_standstill_W_per_K : 0.0);
        toCoolant = e >= 0 ? exchange(ua, c, flows, ambient, tIn, tEl) : 0.0;
        boundary(toCoolant);
        break;
      }
      case ComponentKind::Condenser:
        if (flows && condensers > 0) toCoolant = qCond / condensers;
        break;
      case ComponentKind::Chiller:
        if (flows && chillers > 0) toCoolant = -qEvap / chillers;
        break;
      case ComponentKind::Heater:
        if (flows && inActiveGroup_[d.component]) {
          toCoolant = dp.power_W;
          boundary(toCoolant);
        }
        break;
      case ComponentKind::HeatSource: {
        const double source = dp.heat_W;
        const double tm = y[d.state];
        toCoolant = e >= 0 ? dp.ua_W_per_K * (tm - tEl) : 0.0;
        heat[d.state] += source - toCoolant;
        boundary(source);
        break;
      }
    }
    if (e >= 0) heat[cell] += toCoolant;
  }
  if (out) {
    out->speed_kmh = v * 3.6;
    out->cabin_C = cabin;
    out->interior_C = interior;
    out->battery_C = batteryWeighted;
    out->drivetrainMax_C = dtMax > -1e299 ? dtMax : ambient;
    out->compressor_W = compressor;
    out->cop = compressor > 0 ? cop : 0.0;
    out->condenser_W = qCond;
    out->chiller_W = qEvap;
    out->batteryHeat_W = batteryHeat;
    for (const Device& d : devices_)
      if (d.kind == ComponentKind::Condenser && d.element >= 0) {
        out->condenserOutlet_C = elementTemperature(y, d.element);
        break;
      }
  }
}

ThermalOutputs ThermalModel::outputs(double t, const double* y) const {
  mixJunctions(y);
  double q[kQuadratureCount] = {0, 0, 0, 0};
  ThermalOutputs out;
  devices(t, y, nodeT_, heat_.data(), q, &out);
  return out;
}

double ThermalModel::storedEnergy_J(const double* y) const {
  double e = 0;
  for (int i = 0; i < stateCount_; ++i) e += capacity_[i] * y[i];
  return e;
}

}  // namespace tmsarch
