#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/enumerate/Enumerator.h"
#include "core/model/ProjectFile.h"
#include "core/plant/PlantBuilder.h"
#include "core/sim/CvodeIntegrator.h"
#include "core/sim/GroupFlows.h"
#include "core/sim/Simulator.h"
#include "core/sim/ThermalModel.h"
#include "core/sim/devices/Battery.h"
#include "core/sim/devices/Cabin.h"
#include "core/valves/ValvePlacer.h"

namespace tmsarch {
namespace {

// The default cabin alone, at standstill in a -10 degC cold chamber, with
// 6 kW delivered to its air: the ADAC cold test (16 h soak at -10 degC,
// heat to 20 degC; resources/calibration.md) took 12.5-25.5 min for
// cars that reached it, and a pickup cab is larger. Explicit Euler at 0.25 s
// (the fastest lump, the air, has a time constant of ~15 s).
TEST(CabinCalibration, ColdStartWarmUpMatchesThePublishedRange) {
  const Project& project = defaultProject();
  const Component& cab = project.components[project.componentIndex("CAB")];
  PlantNetwork empty;
  CoolantNetwork coolant(project, empty);
  StateRegistry states;
  Cabin cabin(Cabin::Parameters::of(cab, project.parameters.vehicle.air_density_kg_per_m3), coolant, -1, -10.0, states);
  std::vector<double> y{-10.0, -10.0, -10.0}, heat(3);
  DeviceInputs in;
  in.ambient_C = -10.0;
  in.driving = false;
  BoundaryFlows boundary{};
  DeviceReport report;
  DeviceOutputs out{heat.data(), &boundary, &report};
  const double dt = 0.25;
  double reached18 = -1, reached20 = -1;
  for (double t = 0; t < 3600 && reached20 < 0; t += dt) {
    std::fill(heat.begin(), heat.end(), 0.0);
    cabin.evaluate(y.data(), in, out);
    heat[0] += 6000.0;
    for (int i = 0; i < 3; ++i) y[i] += dt * heat[i] / states.lumps()[i].capacity_J_per_K;
    if (reached18 < 0 && y[0] >= 18) reached18 = t;
    if (y[0] >= 20) reached20 = t;
  }
  ASSERT_GT(reached20, 0);
  EXPECT_GT(reached18, 300.0);  // not within a minute or two
  EXPECT_GT(reached20 / 60, 12.5);
  EXPECT_LT(reached20 / 60, 30.0);
  // Power to hold the cabin air at 20 degC at -10 degC once every lump has
  // settled (ADAC: 1.5-2 kW for cars; the larger pickup envelope needs more).
  const Cabin::Parameters p = Cabin::Parameters::of(cab, project.parameters.vehicle.air_density_kg_per_m3);
  const double fresh = p.blower_kg_per_s * p.freshShare * 1005.0;
  const double shell = 1.0 / (1.0 / p.airShell_W_per_K + 1.0 / p.envelopeUa_W_per_K);
  const double hold = (fresh + shell) * 30.0;
  EXPECT_GT(hold, 1500.0);
  EXPECT_LT(hold, 4000.0);
}

// DC fast charging of the default pack: Ford gives 15-80 % in 41 min for
// the 131 kWh F-150 Lightning; the default profile integrates to that.
TEST(ChargingProfile, FifteenToEightyPercentTakesAboutFortyOneMinutes) {
  const Project& project = defaultProject();
  const Component& bat = project.components[project.componentIndex("BAT")];
  PlantNetwork empty;
  CoolantNetwork coolant(project, empty);
  StateRegistry states;
  Battery pack(Battery::Parameters::of(bat), 1.0, project.parameters.charging, coolant, -1, 20.0, 0.15, states);
  EXPECT_DOUBLE_EQ(pack.chargePower_W(0.3), 155e3);
  EXPECT_DOUBLE_EQ(pack.chargePower_W(0.65), 0.5 * (155e3 + 58e3));
  EXPECT_DOUBLE_EQ(pack.chargePower_W(0.8), 58e3);
  EXPECT_NEAR(pack.chargePower_W(0.801), 29e3, 1e-6);
  EXPECT_DOUBLE_EQ(pack.chargePower_W(0.802), 0.0);
  const double energy = bat.param("capacity_kWh") * 3.6e6;
  double soc = 0.15, t = 0;
  while (soc < 0.8 && t < 1e4) {
    soc += pack.chargePower_W(soc) / energy;  // 1 s steps
    t += 1;
  }
  EXPECT_GT(t / 60, 38.0);
  EXPECT_LT(t / 60, 44.0);
}

Architecture enumeratedArchitecture(const Project& project) {
  std::vector<int> sequence;
  for (const Mode& m : project.modes) sequence.push_back(m.number);
  Architecture arch = architectureFromSequence(project, sequence, BranchPolicy::First);
  placeValves(project, arch);
  return arch;
}

// A charging scenario on an enumerated architecture: the state of charge
// follows the profile to its end and stops there; the pack warms.
TEST(ChargingScenario, ChargesToTheEndStateOfChargeAndConservesEnergy) {
  const Project& project = defaultProject();
  const Architecture arch = enumeratedArchitecture(project);
  const PlantNetwork plant = buildPlant(project, arch);
  Scenario s;
  s.name = "charging";
  s.kind = Scenario::Kind::Fixed;
  s.mode = 7;
  s.duration_s = 3000;
  s.ambient_C = 0;
  s.cabin0_C = s.battery0_C = s.drivetrain0_C = 0;
  const ScenarioResult r = simulateScenario(project, plant, s, defaultDriveCycle());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(r.finalSoc, 0.8, 2e-3);
  const auto soc = r.series.values(Signal::BatterySoc);
  const auto time = r.series.values(Signal::Time);
  double at80 = -1;
  for (std::size_t i = 0; i < soc.size(); ++i)
    if (at80 < 0 && soc[i] >= 0.799) at80 = time[i];
  // 20 -> 50 % at 155 kW, then the linear taper to 58 kW at 80 %, less
  // the thermal system's own load: about 39 min.
  EXPECT_GT(at80 / 60, 36.0);
  EXPECT_LT(at80 / 60, 45.0);
  EXPECT_GT(r.deltaT_battery_K, 5.0);
  EXPECT_LT(r.auditResidual, 1e-3);
  EXPECT_LT(r.energyBalanceResidual, 1e-3);
  // A smaller pack charges faster: capacity matters.
  Project small = project;
  small.components[small.componentIndex("BAT")].params["capacity_kWh"] = 65.5;
  const ScenarioResult half = simulateScenario(small, plant, s, defaultDriveCycle());
  ASSERT_TRUE(half.ok) << half.error;
  const auto socHalf = half.series.values(Signal::BatterySoc);
  EXPECT_GT(socHalf[600], soc[600] + 0.05);
}

// The Jacobian structure each part declares covers every dependency the
// right-hand side really has, in every mode, with the compressor on.
TEST(DeclaredSparsity, CoversEveryDependencyFoundByPerturbation) {
  const Project& project = defaultProject();
  const Architecture arch = enumeratedArchitecture(project);
  const PlantNetwork plant = buildPlant(project, arch);
  for (const Scenario* s : {project.findScenario("fixed-mode-1"), project.findScenario("fixed-mode-11")}) {
    ThermalModel model(project, plant, *s, defaultDriveCycle());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> temperature(-10, 50);
    for (std::size_t m = 0; m < plant.modes.size(); ++m) {
      const HydraulicSolution h = solveHydraulics(project, plant, static_cast<int>(m));
      ASSERT_TRUE(h.converged);
      model.setMode(static_cast<int>(m), h);
      model.setCompressorDemand(1.0);
      const int n = model.stateCount();
      std::vector<double> a(n), b(n);
      for (int i = 0; i < n; ++i) {
        a[i] = temperature(rng);
        b[i] = temperature(rng);
        if (model.lumps()[i].capacity_J_per_K <= 0) a[i] = b[i] = 0.5;  // state of charge
      }
      const CvodeIntegrator::Rhs rhs = [&](double t, const double* y, double* dy) { model.rhs(t, y, dy, nullptr); };
      const SparsityPattern found = detectSparsity(rhs, 100.0, {a, b}, n);
      const SparsityPattern declared = model.sparsity();
      for (int c = 0; c < n; ++c)
        for (int r : found[c])
          EXPECT_TRUE(r == c || std::binary_search(declared[c].begin(), declared[c].end(), r))
              << "mode " << plant.modes[m].mode << ": row " << model.lumps()[r].name << " depends on "
              << model.lumps()[c].name;
    }
  }
}

// Coolant waste on a hand-built loop: the pump drives LCC, then CAB with a
// bypass line beside it. Served flow is CAB's; waste is the bypass flow.
TEST(GroupFlows, WasteIsTheFlowThatBypassesAServedComponent) {
  Project project = defaultProject();
  PlantNetwork plant;
  plant.nodes.resize(4);
  auto element = [&](ElementKind k, int from, int to, int c, const char* label, double length) {
    PlantElement e;
    e.kind = k;
    e.from = from;
    e.to = to;
    e.component = c;
    e.length_m = length;
    e.label = label;
    plant.elements.push_back(e);
  };
  const int lcc = project.componentIndex("LCC"), cab = project.componentIndex("CAB");
  element(ElementKind::Component, 0, 1, lcc, "LCC", 0);
  element(ElementKind::Pump, 1, 2, lcc, "P:LCC", 0);
  element(ElementKind::Component, 2, 3, cab, "CAB", 0);
  element(ElementKind::Line, 2, 3, -1, "L1", 1.0);  // bypass
  element(ElementKind::Line, 3, 0, -1, "L2", 1.0);
  PlantMode m;
  m.mode = 5;
  m.open.assign(plant.elements.size(), true);
  m.activePumps = {1};
  m.groupOfComponent.assign(project.components.size(), -1);
  m.groupOfComponent[lcc] = m.groupOfComponent[cab] = 0;
  plant.modes = {m};
  const HydraulicSolution h = solveHydraulics(project, plant, 0);
  ASSERT_TRUE(h.converged) << h.error;
  const auto groups = groupFlows(project, plant, 0, h);
  ASSERT_EQ(groups.size(), 1u);
  const double lpm = 60000.0;
  EXPECT_EQ(groups[0].pump, "LCC");
  EXPECT_EQ(groups[0].components, (std::vector<std::string>{"CAB", "LCC"}));
  EXPECT_NEAR(groups[0].pumpFlow_Lpm, std::abs(h.flow_m3_per_s[1]) * lpm, 1e-12);
  EXPECT_NEAR(groups[0].servedFlow_Lpm, std::abs(h.flow_m3_per_s[2]) * lpm, 1e-12);
  EXPECT_NEAR(groups[0].waste_Lpm, std::abs(h.flow_m3_per_s[3]) * lpm, 1e-9);
  EXPECT_GT(groups[0].waste_Lpm, 0.3 * groups[0].pumpFlow_Lpm);  // the bypass takes most: it has no component loss
}

}  // namespace
}  // namespace tmsarch
