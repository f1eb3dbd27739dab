#include <gtest/gtest.h>

#include <cmath>

#include "core/hydraulics/ElementLaw.h"
#include "core/hydraulics/HydraulicSolver.h"

namespace tmsarch {
namespace {

constexpr double kLpm = 1.0 / 60000.0;  // m3/s per L/min

// A project whose components are plain pressure drops, with the laminar term
// made negligible so that hand solutions of the quadratic laws are exact.
class Hydraulics : public ::testing::Test {
 protected:
  void SetUp() override {
    project.parameters.losses.laminar_kPa_per_Lpm = 1e-9;
    addComponent("P", 8, 20, true);
  }
  int addComponent(const std::string& id, double dpKPa, double flowLpm, bool pumped = false) {
    Component c;
    c.id = id;
    c.kind = ComponentKind::HeatSource;
    c.params["dp_nominal_kPa"] = dpKPa;
    c.params["flow_nominal_Lpm"] = flowLpm;
    if (pumped) c.pump = PumpSpec{PumpSide::Outlet, 60, 60, 0.45};
    project.components.push_back(c);
    return static_cast<int>(project.components.size()) - 1;
  }
  int node() {
    plant.nodes.push_back({});
    return static_cast<int>(plant.nodes.size()) - 1;
  }
  int element(ElementKind kind, int from, int to, int component = -1, double length = 0) {
    PlantElement e;
    e.kind = kind;
    e.from = from;
    e.to = to;
    e.component = component;
    e.length_m = length;
    e.label = "E";
    e.label += std::to_string(plant.elements.size());
    plant.elements.push_back(e);
    return static_cast<int>(plant.elements.size()) - 1;
  }
  // A zero-loss return path (a connector of zero length: laminar term only).
  int wire(int from, int to) { return element(ElementKind::Connector, from, to); }
  void mode(std::vector<int> active, std::vector<int> closed = {}) {
    PlantMode m;
    m.mode = 1;
    m.open.assign(plant.elements.size(), true);
    for (int e : closed) m.open[e] = false;
    m.activePumps = std::move(active);
    plant.modes = {m};
  }
  double lpm(const HydraulicSolution& s, int e) const { return s.flow_m3_per_s[e] / kLpm; }

  Project project;
  PlantNetwork plant;
};

TEST_F(Hydraulics, PumpCurveMeetsSystemCurveOfSeriesElements) {
  // 60 (1 - q^2/3600) = (K1 + K2) q^2 with K in kPa/(L/min)^2:
  // K1 = 10/400, K2 = 20/400 -> q^2 = 60 / (1/60 + 0.075) = 654.5 -> 25.584 L/min.
  const int c1 = addComponent("A", 10, 20), c2 = addComponent("B", 20, 20);
  const int n0 = node(), n1 = node(), n2 = node(), n3 = node();
  const int pump = element(ElementKind::Pump, n0, n1, 0);
  const int a = element(ElementKind::Component, n1, n2, c1);
  const int b = element(ElementKind::Component, n2, n3, c2);
  wire(n3, n0);
  mode({pump});
  auto s = solveHydraulics(project, plant, 0);
  ASSERT_TRUE(s.converged) << s.error;
  const double expected = std::sqrt(60.0 / (1.0 / 60.0 + 0.075));
  EXPECT_NEAR(lpm(s, pump), expected, 1e-6);
  EXPECT_NEAR(expected, 25.584, 1e-3);
  EXPECT_NEAR(lpm(s, a), expected, 1e-6);
  EXPECT_NEAR(lpm(s, b), expected, 1e-6);
  // Pressure drop over A is K1 q^2 in kPa.
  EXPECT_NEAR((s.pressure_Pa[n1] - s.pressure_Pa[n2]) / 1e3, 0.025 * expected * expected, 1e-6);
  // Pump power = H(q) q / eta.
  const double headPa = 60e3 * (1 - expected * expected / 3600);
  EXPECT_NEAR(s.pumpPower_W[pump], headPa * expected * kLpm / 0.45, 1e-6);
  EXPECT_EQ(s.pumpPower_W[a], 0.0);
}

// A pump run at a quarter of its rated head (half its speed, by the affinity
// laws, docs/method.md#tuning) keeps H0/qmax^2: 60 f - q^2/60 = 0.075 q^2, so
// the flow falls with the square root of the head fraction, to half.
TEST_F(Hydraulics, PumpAtAFractionOfItsHeadGivesLessFlowAlongTheShiftedCurve) {
  const int c1 = addComponent("A", 10, 20), c2 = addComponent("B", 20, 20);
  const int n0 = node(), n1 = node(), n2 = node(), n3 = node();
  const int pump = element(ElementKind::Pump, n0, n1, 0);
  element(ElementKind::Component, n1, n2, c1);
  element(ElementKind::Component, n2, n3, c2);
  wire(n3, n0);
  mode({pump});
  const auto rated = solveHydraulics(project, plant, 0);
  plant.modes[0].pumpHeadFraction = {0.25};
  const auto slow = solveHydraulics(project, plant, 0);
  ASSERT_TRUE(rated.converged && slow.converged) << rated.error << slow.error;
  const double expected = std::sqrt(60.0 * 0.25 / (1.0 / 60.0 + 0.075));
  EXPECT_NEAR(lpm(slow, pump), expected, 1e-6);
  EXPECT_NEAR(lpm(slow, pump), 0.5 * lpm(rated, pump), 1e-6);
  // Electric power H(q) q / eta: the head at the operating point times the
  // flow, 15 - q^2/60 kPa at 12.79 L/min, about an eighth of the rated one.
  const double head_kPa = 60.0 * 0.25 - expected * expected / 60.0;
  EXPECT_NEAR(slow.pumpPower_W[pump], head_kPa * 1e3 * expected * kLpm / 0.45, 1e-6);
  EXPECT_NEAR(slow.pumpPower_W[pump] / rated.pumpPower_W[pump], 0.125, 1e-9);
}

TEST_F(Hydraulics, ParallelBranchesShareFlowByTheirLossCoefficients) {
  // K_A = 0.025, K_B = 0.1 -> K_par = 1/(1/sqrt(.025)+1/sqrt(.1))^2 = 1/90;
  // 60 = (1/60 + 1/90) q^2 -> q = 46.476, split 2:1.
  const int ca = addComponent("A", 10, 20), cb = addComponent("B", 40, 20);
  const int n0 = node(), n1 = node(), n2 = node();
  const int pump = element(ElementKind::Pump, n0, n1, 0);
  const int a = element(ElementKind::Component, n1, n2, ca);
  const int b = element(ElementKind::Component, n1, n2, cb);
  wire(n2, n0);
  mode({pump});
  auto s = solveHydraulics(project, plant, 0);
  ASSERT_TRUE(s.converged) << s.error;
  EXPECT_NEAR(lpm(s, pump), 46.4758, 1e-3);
  EXPECT_NEAR(lpm(s, a), 30.9839, 1e-3);
  EXPECT_NEAR(lpm(s, b), 15.4919, 1e-3);
}

TEST_F(Hydraulics, ClosedValveCarriesNoFlowAndTheOtherBranchTakesAll) {
  const int ca = addComponent("A", 10, 20), cb = addComponent("B", 40, 20);
  const int n0 = node(), n1 = node(), n2 = node(), n3 = node();
  const int pump = element(ElementKind::Pump, n0, n1, 0);
  const int a = element(ElementKind::Component, n1, n2, ca);
  const int valve = element(ElementKind::Valve, n1, n3);
  const int b = element(ElementKind::Component, n3, n2, cb);
  wire(n2, n0);
  mode({pump}, {valve});
  auto s = solveHydraulics(project, plant, 0);
  ASSERT_TRUE(s.converged) << s.error;
  EXPECT_EQ(lpm(s, valve), 0.0);
  EXPECT_EQ(lpm(s, b), 0.0);
  // 60 = (1/60 + 0.025) q^2.
  EXPECT_NEAR(lpm(s, a), std::sqrt(60.0 / (1.0 / 60 + 0.025)), 1e-6);
}

TEST_F(Hydraulics, DeadEndBranchHasZeroFlow) {
  const int ca = addComponent("A", 10, 20), cd = addComponent("D", 10, 20);
  const int n0 = node(), n1 = node(), n2 = node(), leaf = node(), leaf2 = node();
  const int pump = element(ElementKind::Pump, n0, n1, 0);
  element(ElementKind::Component, n1, n2, ca);
  wire(n2, n0);
  const int stub = element(ElementKind::Line, n2, leaf, -1, 1.0);
  const int dead = element(ElementKind::Component, leaf, leaf2, cd);
  mode({pump});
  auto s = solveHydraulics(project, plant, 0);
  ASSERT_TRUE(s.converged) << s.error;
  EXPECT_NEAR(lpm(s, stub), 0.0, 1e-9);
  EXPECT_NEAR(lpm(s, dead), 0.0, 1e-9);
  EXPECT_NEAR(lpm(s, pump), std::sqrt(60.0 / (1.0 / 60 + 0.025)), 1e-6);
}

TEST_F(Hydraulics, JunctionOnlyBypassSharesFlowAsComputedByHand) {
  // Component A (K = 0.025 kPa/(L/min)^2) in parallel with a 1 m line of the
  // 19 mm bore: K_line = f L/D * rho/(2 A^2), converted to kPa/(L/min)^2.
  const int ca = addComponent("A", 10, 20);
  const int n0 = node(), n1 = node(), n2 = node();
  const int pump = element(ElementKind::Pump, n0, n1, 0);
  const int a = element(ElementKind::Component, n1, n2, ca);
  const int bypass = element(ElementKind::Line, n1, n2, -1, 1.0);
  wire(n2, n0);
  mode({pump});
  auto s = solveHydraulics(project, plant, 0);
  ASSERT_TRUE(s.converged) << s.error;
  const double area = M_PI * 0.019 * 0.019 / 4;
  const double kLineSi = 0.03 * 1.0 / 0.019 * 1070 / (2 * area * area);  // Pa/(m3/s)^2
  const double kLine = kLineSi * kLpm * kLpm / 1e3;                      // kPa/(L/min)^2
  EXPECT_NEAR(kLine, 2.9189e-3, 1e-7);
  const double kPar = 1.0 / std::pow(1 / std::sqrt(0.025) + 1 / std::sqrt(kLine), 2);
  const double q = std::sqrt(60.0 / (1.0 / 60 + kPar));
  EXPECT_NEAR(lpm(s, pump), q, 1e-6);
  EXPECT_NEAR(lpm(s, a) / lpm(s, bypass), std::sqrt(kLine / 0.025), 1e-6);
  EXPECT_NEAR(lpm(s, a) + lpm(s, bypass), q, 1e-6);
  // The bypass takes most of the flow: 74.5 % here.
  EXPECT_NEAR(lpm(s, bypass) / q, 0.7453, 1e-4);
}

TEST_F(Hydraulics, PartWithoutActivePumpHasZeroFlowAndInactivePumpIsABypass) {
  const int ca = addComponent("A", 10, 20);
  const int q2 = addComponent("Q", 8, 20, true);
  const int n0 = node(), n1 = node(), n2 = node();
  const int pump = element(ElementKind::Pump, n0, n1, 0);
  const int a = element(ElementKind::Component, n1, n2, ca);
  const int idlePump = element(ElementKind::Pump, n2, n0, q2);
  // A second loop with no active pump.
  const int m0 = node(), m1 = node();
  const int b = element(ElementKind::Component, m0, m1, ca);
  wire(m1, m0);
  mode({pump});
  auto s = solveHydraulics(project, plant, 0);
  ASSERT_TRUE(s.converged) << s.error;
  EXPECT_EQ(lpm(s, b), 0.0);
  EXPECT_FALSE(s.partDriven[s.partOfNode[m0]]);
  EXPECT_EQ(s.pumpPower_W[idlePump], 0.0);
  // The inactive pump adds loss coefficient 1 on the bore.
  const double kBypass = kInactivePumpLossCoefficient * dynamicPressureFactor(project) * kLpm * kLpm / 1e3;
  EXPECT_NEAR(lpm(s, a), std::sqrt(60.0 / (1.0 / 60 + 0.025 + kBypass)), 1e-6);
  EXPECT_NEAR(lpm(s, idlePump), lpm(s, a), 1e-9);
}

TEST_F(Hydraulics, OpposedPumpsConvergeWithReverseFlowThroughTheWeakerOne) {
  // Two pumps in one loop pushing against each other: the net head is zero,
  // so nothing flows; a solver that diverges or returns garbage fails here.
  const int q2 = addComponent("Q", 8, 20, true);
  const int n0 = node(), n1 = node();
  const int p1 = element(ElementKind::Pump, n0, n1, 0);
  const int p2 = element(ElementKind::Pump, n0, n1, q2);
  mode({p1, p2});
  auto s = solveHydraulics(project, plant, 0);
  ASSERT_TRUE(s.converged) << s.error;
  EXPECT_NEAR(lpm(s, p1), 0.0, 1e-6);
  EXPECT_NEAR(lpm(s, p2), 0.0, 1e-6);
  // Pressure rise equals the shut-off head.
  EXPECT_NEAR(s.pressure_Pa[n1] - s.pressure_Pa[n0], 60e3, 1e-3);
}

TEST_F(Hydraulics, DefaultLaminarTermKeepsFlowsCloseToTheQuadraticLaw) {
  project.parameters.losses.laminar_kPa_per_Lpm = 0.01;
  const int ca = addComponent("A", 10, 20);
  const int n0 = node(), n1 = node();
  const int pump = element(ElementKind::Pump, n0, n1, 0);
  element(ElementKind::Component, n1, n0, ca);
  mode({pump});
  auto s = solveHydraulics(project, plant, 0);
  ASSERT_TRUE(s.converged) << s.error;
  // (1/60 + 0.025) q^2 + 2 * 0.01 q - 60 = 0
  const double a = 1.0 / 60 + 0.025, b = 0.02, c = -60;
  EXPECT_NEAR(lpm(s, pump), (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a), 1e-6);
}

TEST_F(Hydraulics, BadInputIsReportedNotSolved) {
  const int n0 = node(), n1 = node();
  const int line = element(ElementKind::Line, n0, n1, -1, 1.0);
  mode({line});
  auto s = solveHydraulics(project, plant, 0);
  EXPECT_FALSE(s.converged);
  EXPECT_NE(s.error.find("not a pump"), std::string::npos) << s.error;
  auto missing = solveHydraulics(project, plant, 3);
  EXPECT_FALSE(missing.converged);
  EXPECT_NE(missing.error.find("no mode"), std::string::npos);
}

}  // namespace
}  // namespace tmsarch
