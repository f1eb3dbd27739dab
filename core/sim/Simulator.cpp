#include "sim/Simulator.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

#include "hydraulics/HydraulicSolver.h"
#include "sim/CvodeIntegrator.h"
#include "sim/ModeSelector.h"
#include "sim/PiController.h"
#include "sim/ThermalModel.h"

namespace tmsarch {
namespace {

constexpr double kJoulePerKwh = 3.6e6;
constexpr double kMinPhysical_C = -100.0, kMaxPhysical_C = 300.0;
constexpr double kLpm = 60000.0;  // L/min per m3/s

class SimulationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<std::string> elementNames(const PlantNetwork& plant) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (std::size_t e = 0; e < plant.elements.size(); ++e) {
    const std::string index = std::to_string(e);
    std::string n = plant.elements[e].label;
    if (n.empty()) n.append("E").append(index);
    if (!seen.insert(n).second) n.append("#").append(index);
    seen.insert(n);
    names.push_back(n);
  }
  return names;
}

// Runs one scenario; throws SimulationFailure with the reason.
class ScenarioRun {
 public:
  ScenarioRun(const Project& project, const PlantNetwork& plant, const Scenario& scenario, const DriveCycle& cycle,
              const CancelFlag* cancel)
      : project_(project),
        plant_(plant),
        scenario_(scenario),
        cancel_(cancel),
        model_(project, plant, scenario, cycle),
        hydraulics_(plant.modes.size()) {}

  void run(ScenarioResult& r) {
    const auto& control = project_.parameters.control;
    const double dt = control.sample_s > 0 ? control.sample_s : 1.0;
    const int n = model_.stateCount();
    const int total = n + ThermalModel::kQuadratureCount;
    std::vector<double> y = model_.initialState();
    y.resize(total, 0.0);
    const std::vector<double> y0 = y;

    // Choose the starting mode.
    int current = -1;
    std::optional<ModeSelector> selector;
    if (scenario_.kind == Scenario::Kind::Fixed) {
      for (std::size_t i = 0; i < plant_.modes.size(); ++i)
        if (plant_.modes[i].mode == scenario_.mode) current = static_cast<int>(i);
      if (current < 0)
        throw SimulationFailure("the architecture has no routing for mode " + std::to_string(scenario_.mode));
    } else {
      std::vector<ModeSelector::Candidate> candidates;
      for (std::size_t i = 0; i < plant_.modes.size(); ++i) {
        const int mi = project_.modeIndex(plant_.modes[i].mode);
        if (mi >= 0 && project_.modes[mi].conditions.vehicle == VehicleState::Driving)
          candidates.push_back({static_cast<int>(i), project_.modes[mi].conditions});
      }
      selector.emplace(std::move(candidates), control.hysteresis_K, control.min_dwell_s);
      current = selector->initial(supervisorInputs(model_.outputs(0, y.data())));
      if (current < 0) throw SimulationFailure("no driving mode of the architecture fits the scenario");
    }
    enterMode(current);
    r.modesVisited.push_back(plant_.modes[current].mode);

    std::vector<double> abstol(total, project_.parameters.absolute_tolerance_K);
    // The energy integrals need 1e-5 of the energy moved (~1-10 MJ), not
    // 1 J: 100 J keeps them from limiting the step while their Newton
    // convergence still keeps the balance residual near 1e-5.
    for (int i = n; i < total; ++i) abstol[i] = 1e2;  // joules
    const CvodeIntegrator::Rhs rhs = [this, n](double t, const double* s, double* ds) { model_.rhs(t, s, ds, ds + n); };
    CvodeIntegrator integrator(total, rhs, project_.parameters.relative_tolerance, abstol);
    std::string error;
    configureSolver(integrator, rhs, 0.0, y, n);
    if (!integrator.start(0.0, y.data(), &error)) throw SimulationFailure(error);

    PiController cabinPi(control.cabin_kp_per_K, control.cabin_ti_s);
    PiController chargePi(control.charge_kp_per_K, control.charge_ti_s);
    const std::vector<std::string> names = elementNames(plant_);
    setColumns(r.series, names);

    const double duration = scenario_.duration_s;
    if (!(duration > 0)) throw SimulationFailure("the scenario duration must be positive");
    const long samples = static_cast<long>(std::ceil(duration / dt - 1e-9));
    double compressorJ = 0, pumpJ = 0, fanJ = 0, heaterJ = 0, usefulJ = 0, switchTime = 0;
    double batteryMax = scenario_.battery0_C;
    for (long k = 0; k <= samples; ++k) {
      const double t = std::min(k * dt, duration);
      ThermalOutputs out = model_.outputs(t, y.data());
      if (selector && k > 0) {
        const int next = selector->next(current, t - switchTime, supervisorInputs(out));
        if (next != current) {
          current = next;
          enterMode(current);
          configureSolver(integrator, rhs, t, y, n);
          if (!integrator.start(t, y.data(), &error)) throw SimulationFailure(error);
          switchTime = t;
          r.modesVisited.push_back(plant_.modes[current].mode);
        }
      }
      const ModeConditions& cond = conditions(current);
      double duty = 0;
      if (cond.vehicle == VehicleState::Charging) {
        duty = chargePi.update(control.charge_supply_C - out.condenserOutlet_C, dt, model_.compressorAvailable());
      } else if (cond.cabin != CabinNeed::Off) {
        const double e = scenario_.cabinSetpoint_C - out.cabin_C;
        duty = cabinPi.update(cond.cabin == CabinNeed::Heat ? e : -e, dt, model_.compressorAvailable());
      }
      model_.setCompressorDuty(duty);
      out = model_.outputs(t, y.data());
      batteryMax = std::max(batteryMax, out.battery_C);
      record(r.series, t, current, out, y.data());
      if (k == samples) break;

      const double step = std::min(dt, duration - t);
      compressorJ += out.compressor_W * step;
      pumpJ += model_.pumpPower_W() * step;
      fanJ += model_.fanPower_W() * step;
      heaterJ += model_.heaterPower_W() * step;
      const double qBefore = usefulQuadrature(cond, y.data(), n);
      if (!integrator.advance(t + step, y.data(), &error)) throw SimulationFailure(error);
      usefulJ += usefulQuadrature(cond, y.data(), n) - qBefore;
      for (int i = 0; i < n; ++i)
        if (!std::isfinite(y[i]) || y[i] < kMinPhysical_C || y[i] > kMaxPhysical_C)
          throw SimulationFailure("non-physical temperature " + std::to_string(y[i]) +
                                  " degC at t = " + std::to_string(t + step) + " s");
      if (cancelled(cancel_)) throw SimulationFailure("cancelled");
    }

    const ThermalOutputs start = model_.outputs(0, y0.data());
    const ThermalOutputs end = model_.outputs(duration, y.data());
    r.deltaT_cabin_K = end.cabin_C - start.cabin_C;
    r.deltaT_battery_K = end.battery_C - start.battery_C;
    r.batteryRise_K = batteryMax - start.battery_C;
    r.compressorEnergy_kWh = compressorJ / kJoulePerKwh;
    r.pumpEnergy_kWh = pumpJ / kJoulePerKwh;
    r.heaterEnergy_kWh = heaterJ / kJoulePerKwh;
    r.energy_kWh = (compressorJ + pumpJ + heaterJ) / kJoulePerKwh;
    r.fanEnergy_kWh = fanJ / kJoulePerKwh;
    r.meanCop = compressorJ > 0 ? usefulJ / compressorJ : 0.0;
    r.tComfort_C = scenario_.cabin0_C + 0.9 * (scenario_.cabinSetpoint_C - scenario_.cabin0_C);
    r.tHeat_s = comfortTime(r.series, r.tComfort_C);
    const double stored = model_.storedEnergy_J(y.data()) - model_.storedEnergy_J(y0.data());
    const double net = y[n + ThermalModel::kNetBoundary];
    const double moved = y[n + ThermalModel::kMoved];
    r.energyMoved_kWh = moved / kJoulePerKwh;
    r.energyBalanceResidual = moved > 0 ? std::abs(stored - net) / moved : 0.0;
    r.rhsEvaluations = integrator.rhsEvaluations();
    r.solverSteps = integrator.steps();
    r.ok = true;
  }

 private:
  const ModeConditions& conditions(int plantMode) const {
    static const ModeConditions kNone{};
    const int mi = project_.modeIndex(plant_.modes[plantMode].mode);
    return mi >= 0 ? project_.modes[mi].conditions : kNone;
  }

  SupervisorInputs supervisorInputs(const ThermalOutputs& out) const {
    SupervisorInputs in;
    in.ambient_C = scenario_.ambient_C;
    in.cabinSetpoint_C = scenario_.cabinSetpoint_C;
    in.battery_C = out.battery_C;
    in.drivetrainMax_C = out.drivetrainMax_C;
    in.vehicle = VehicleState::Driving;
    return in;
  }

  void enterMode(int plantMode) {
    auto& h = hydraulics_[plantMode];
    if (!h) {
      h = solveHydraulics(project_, plant_, plantMode);
      if (!h->converged) throw SimulationFailure("hydraulics: " + h->error);
    }
    model_.setMode(plantMode, *h);
    currentHydraulics_ = &*h;
  }

  // The Jacobian's sparsity changes with the flows: detect it at the
  // current state and at a shifted one (so that no dependency hides behind
  // an equal temperature), with the compressor on so that the heat pump's
  // couplings are seen.
  void configureSolver(CvodeIntegrator& integrator, const CvodeIntegrator::Rhs& rhs, double t,
                       const std::vector<double>& y, int n) {
    std::vector<double> shifted = y;
    for (int i = 0; i < n; ++i) shifted[i] += 3.0 + 2.0 * std::sin(1.7 * i);
    model_.setCompressorDuty(1.0);
    integrator.setSparsity(detectSparsity(rhs, t, {y, shifted}, n));
  }

  // Heat the cycle delivers for the mode's purpose: the condenser's in
  // heating and charging modes, the chiller's in cooling modes.
  static double usefulQuadrature(const ModeConditions& cond, const double* y, int n) {
    return cond.cabin == CabinNeed::Cool ? y[n + ThermalModel::kChiller] : y[n + ThermalModel::kCondenser];
  }

  void setColumns(TimeSeries& s, const std::vector<std::string>& names) const {
    s.columns = {"time_s",      "mode",       "speed_kmh",      "T_cabin_C",        "T_interior_C",
                 "T_battery_C", "T_DT_max_C", "P_compressor_W", "P_pumps_W",        "P_fans_W",
                 "COP",         "Q_LCC_W",    "Q_CHL_W",        "Q_battery_joule_W"};
    for (const auto& nm : names) s.columns.push_back("T_" + nm + "_C");
    for (const auto& nm : names) s.columns.push_back("q_" + nm + "_Lpm");
  }

  void record(TimeSeries& s, double t, int plantMode, const ThermalOutputs& o, const double* y) const {
    std::vector<double> row{t,
                            static_cast<double>(plant_.modes[plantMode].mode),
                            o.speed_kmh,
                            o.cabin_C,
                            o.interior_C,
                            o.battery_C,
                            o.drivetrainMax_C,
                            o.compressor_W,
                            model_.pumpPower_W(),
                            model_.fanPower_W(),
                            o.cop,
                            o.condenser_W,
                            o.chiller_W,
                            o.batteryHeat_W};
    const int ne = static_cast<int>(plant_.elements.size());
    for (int e = 0; e < ne; ++e) row.push_back(model_.elementTemperature(y, e));
    for (int e = 0; e < ne; ++e) row.push_back(currentHydraulics_->flow_m3_per_s[e] * kLpm);
    s.rows.push_back(std::move(row));
  }

  // First time the cabin passes T_comfort (SPEC 9, Eqs. 7-8), linearly
  // interpolated between samples; in the direction of the setpoint.
  std::optional<double> comfortTime(const TimeSeries& s, double comfort) const {
    const double dir = scenario_.cabinSetpoint_C >= scenario_.cabin0_C ? 1.0 : -1.0;
    if (scenario_.cabinSetpoint_C == scenario_.cabin0_C) return 0.0;
    constexpr int kTime = 0, kCabin = 3;
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      const double v = dir * (s.rows[i][kCabin] - comfort);
      if (v <= 0) continue;
      if (i == 0) return 0.0;
      const double prev = dir * (s.rows[i - 1][kCabin] - comfort);
      const double f = -prev / (v - prev);
      return s.rows[i - 1][kTime] + f * (s.rows[i][kTime] - s.rows[i - 1][kTime]);
    }
    return std::nullopt;
  }

  const Project& project_;
  const PlantNetwork& plant_;
  const Scenario& scenario_;
  const CancelFlag* cancel_;
  ThermalModel model_;
  std::vector<std::optional<HydraulicSolution>> hydraulics_;
  const HydraulicSolution* currentHydraulics_ = nullptr;
};

}  // namespace

ScenarioResult simulateScenario(const Project& project, const Architecture& /*arch*/, const PlantNetwork& plant,
                                const Scenario& scenario, const DriveCycle& cycle, const CancelFlag* cancel) {
  ScenarioResult r;
  r.scenario = scenario.name;
  r.kind = scenario.kind;
  r.mode = scenario.mode;
  try {
    if (cycle.time_s.size() < 2) throw SimulationFailure("the drive cycle has fewer than two samples");
    ScenarioRun run(project, plant, scenario, cycle, cancel);
    run.run(r);
  } catch (const std::exception& e) {
    r.ok = false;
    r.error = e.what();
    r.series = {};
  }
  return r;
}

}  // namespace tmsarch
