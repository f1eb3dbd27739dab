#include <gtest/gtest.h>

#include <cmath>

#include "core/hydraulics/HydraulicSolver.h"
#include "core/sim/CvodeIntegrator.h"
#include "core/sim/ThermalModel.h"

namespace tmsarch {
namespace {

// Builds a single-loop plant: the given components in series (the first one
// pumped), joined by 1 m lines, all in one active group.
struct Loop {
  Project project;
  PlantNetwork plant;
  Scenario scenario;
  DriveCycle standstill = parseDriveCycle("time_s,speed_kmh\n0,0\n10000,0\n", "standstill.csv");

  void build(int lines) {
    const int nc = static_cast<int>(project.components.size());
    auto node = [&] {
      plant.nodes.push_back({});
      return static_cast<int>(plant.nodes.size()) - 1;
    };
    auto element = [&](ElementKind k, int from, int to, int c, const std::string& label) {
      PlantElement e;
      e.kind = k;
      e.from = from;
      e.to = to;
      e.component = c;
      e.length_m = k == ElementKind::Line ? 1.0 : 0.0;
      e.label = label;
      plant.elements.push_back(e);
    };
    const int start = node();
    int at = start;
    for (int c = 0; c < nc; ++c) {
      int next = node();
      element(ElementKind::Component, at, next, c, project.components[c].id);
      at = next;
      if (c == 0) {
        next = node();
        element(ElementKind::Pump, at, next, 0, "P");
        at = next;
      }
      const int linesHere = c == nc - 1 ? lines - (nc - 1) : 1;
      for (int l = 0; l < linesHere; ++l) {
        next = (c == nc - 1 && l == linesHere - 1) ? start : node();
        std::string label = "L";
        label += std::to_string(plant.elements.size());
        element(ElementKind::Line, at, next, -1, label);
        at = next;
      }
    }
    PlantMode m;
    m.mode = 1;
    m.open.assign(plant.elements.size(), true);
    m.activePumps = {1};
    m.groupOfComponent.assign(nc, 0);
    plant.modes = {m};
  }

  // Integrates for `seconds`; returns the final state (with quadratures).
  std::vector<double> run(ThermalModel& model, double seconds) {
    auto h = solveHydraulics(project, plant, 0);
    EXPECT_TRUE(h.converged) << h.error;
    model.setMode(0, h);
    const int n = model.stateCount(), total = n + ThermalModel::kQuadratureCount;
    std::vector<double> y = model.initialState();
    y.resize(total, 0.0);
    CvodeIntegrator integ(
        total, [&](double t, const double* s, double* ds) { model.rhs(t, s, ds, ds + n); }, 1e-7,
        std::vector<double>(total, 1e-6));
    std::string error;
    EXPECT_TRUE(integ.start(0, y.data(), &error)) << error;
    for (int t = 1; t <= static_cast<int>(seconds); ++t) EXPECT_TRUE(integ.advance(t, y.data(), &error)) << error;
    return y;
  }
};

Component pumped(Component c) {
  c.pump = PumpSpec{};
  return c;
}

class SteadyLoop : public ::testing::TestWithParam<int> {};

// Lines split into n cells (transport delay) change the dynamics, not the
// steady state.
TEST_P(SteadyLoop, MatchesEpsilonNtuOfBatteryAndRadiator) {
  Loop loop;
  loop.project.parameters.lines.cells = GetParam();
  Component bat{"BAT", "battery", ComponentKind::Battery, std::nullopt, {}};
  // A pack too heavy to cool down, without Joule heat or ambient loss.
  bat.params = {
      {"pack_mass_kg", 1e6}, {"specific_heat_J_per_kgK", 1000.0}, {"r25_mOhm", 0.0}, {"ambient_ua_W_per_K", 0.0}};
  Component rad{"RAD", "radiator", ComponentKind::Radiator, std::nullopt, {}};
  loop.project.components = {pumped(bat), rad};
  loop.project.parameters.lines.loss_ua_W_per_K = 0;
  loop.scenario.ambient_C = 0;
  loop.scenario.battery0_C = 40;
  loop.build(2);
  ThermalModel model(loop.project, loop.plant, loop.scenario, loop.standstill);
  EXPECT_EQ(model.stateCount(), 3 + 2 * GetParam() + 2);  // BAT, P, RAD, 2 lines; pack temperature and charge
  const auto y = loop.run(model, 600);
  const double tb = y[model.stateCount() - 2];
  const auto h = solveHydraulics(loop.project, loop.plant, 0);
  const double c = 1070.0 * 3400.0 * std::abs(model.flow_m3_per_s(0));
  const double pumpHeat = h.pumpPower_W[1] * PumpSpec{}.efficiency;
  ASSERT_GT(pumpHeat, 0.0);
  // Radiator at standstill with its fan on: 0.8 kg/s of air, UA 400 W/K;
  // the air is the smaller capacity rate.
  const double cAir = 0.8 * 1005.0;
  ASSERT_LT(cAir, c);
  const double ntu = 400.0 / cAir, cr = cAir / c;
  const double epsR = 1 - std::exp(std::pow(ntu, 0.22) / cr * (std::exp(-cr * std::pow(ntu, 0.78)) - 1));
  const double er = epsR * cAir / c;            // share of the radiator inflow's excess removed
  const double eb = 1 - std::exp(-1000.0 / c);  // cold plate, pack as a reservoir
  // T1 = (1-eb) T2 + eb Tb (pack outlet); pump adds Ph/c; T2 = (1-er)(T1 + Ph/c).
  const double t1 = (eb * tb + (1 - eb) * (1 - er) * pumpHeat / c) / (1 - (1 - eb) * (1 - er));
  const double t2 = (1 - er) * (t1 + pumpHeat / c);
  EXPECT_NEAR(model.elementTemperature(y.data(), 0), t1, 2e-3);
  const int radElement = 3;  // BAT, P, L, RAD, L
  EXPECT_NEAR(model.elementTemperature(y.data(), radElement), t2, 2e-3);
  EXPECT_GT(t1 - t2, 1.0);  // a real temperature drop, not a trivial case
  const int n = model.stateCount();
  const double stored = model.storedEnergy_J(y.data()) - model.storedEnergy_J(model.initialState().data());
  EXPECT_NEAR(stored, y[n + ThermalModel::kNetBoundary], 1e-6 * y[n + ThermalModel::kMoved]);
}

INSTANTIATE_TEST_SUITE_P(LineCells, SteadyLoop, ::testing::Values(1, 4));

TEST(ThermalModel, LumpedLoopWarmsUpAsAFirstOrderSystem) {
  Loop loop;
  Component src{"SRC", "heat source", ComponentKind::HeatSource, std::nullopt, {}};
  src.params = {{"heat_W", 100.0}, {"thermal_mass_J_per_K", 1.0}, {"ua_W_per_K", 1e5}};
  loop.project.components = {pumped(src)};
  loop.scenario.ambient_C = 0;
  loop.build(4);  // 4 lines at 0.5 W/K: UA = 2 W/K to ambient
  ThermalModel model(loop.project, loop.plant, loop.scenario, loop.standstill);
  const auto& lumps = model.lumps();
  double capacity = 0;
  for (std::size_t i = 0; i + 1 < lumps.size(); ++i) capacity += lumps[i].capacity_J_per_K;
  const double tau = capacity / 2.0;
  EXPECT_NEAR(tau, 3023, 5);
  const auto h = solveHydraulics(loop.project, loop.plant, 0);
  const double pumpHeat = h.pumpPower_W[1] * PumpSpec{}.efficiency;
  const auto y = loop.run(model, 3000);
  double mean = 0;
  for (std::size_t i = 0; i + 1 < lumps.size(); ++i) mean += lumps[i].capacity_J_per_K * y[i] / capacity;
  EXPECT_NEAR(mean, (100.0 + pumpHeat) / 2.0 * (1 - std::exp(-3000 / tau)), 0.05);
}

}  // namespace
}  // namespace tmsarch
