// Per-line flows of a mode on the hand architecture: what the drawings'
// arrows and the exports' flow columns show.
#include <gtest/gtest.h>

#include <cmath>

#include "core/hydraulics/LineFlows.h"
#include "core/plant/PlantBuilder.h"
#include "tests/core/valves/HandArchitectures.h"

namespace tmsarch {
namespace {

// Sum of the flows entering `node` (positive a -> b leaves a, enters b).
double netInflow(const Architecture& a, const std::vector<double>& flow, int node) {
  double in = 0;
  for (std::size_t l = 0; l < a.lines.size(); ++l) {
    if (a.lines[l].b == node) in += flow[l];
    if (a.lines[l].a == node) in -= flow[l];
  }
  return in;
}

TEST(LineFlows, ConserveFlowAtEveryNodeAndStopAtClosedValvesAndIdleLoops) {
  const Project p = testing::modes1And3Project();
  const Architecture a = testing::handArchitectureWithValves(p);
  const LineFlows f = lineFlowsInMode(p, a, 0);  // mode 1 closes 8 and 9; DT and RAD2 idle
  ASSERT_TRUE(f.ok) << f.error;
  ASSERT_EQ(f.flow_Lpm.size(), a.lines.size());
  for (std::size_t n = 0; n < a.nodes.size(); ++n)
    EXPECT_NEAR(netInflow(a, f.flow_Lpm, static_cast<int>(n)), 0.0, 1e-6) << "node " << n;
  for (int l : {8, 9, 10, 11, 12, 13}) EXPECT_EQ(f.flow_Lpm[l], 0.0) << l;
  for (int l : {0, 1, 2, 3, 4, 5, 6, 7, 14, 15}) EXPECT_GT(std::abs(f.flow_Lpm[l]), 0.1) << l;
  // CHL and RAD1 form a loop of lines 14 (RAD1 -> CHL as written) and 15
  // (CHL -> RAD1): one circulation, so the written directions carry equal
  // flows of the same sign.
  EXPECT_NEAR(f.flow_Lpm[14], f.flow_Lpm[15], 1e-9);
}

TEST(LineFlows, SignFollowsTheFileNotThePlantOrientation) {
  const Project p = testing::modes1And3Project();
  const Architecture a = testing::handArchitectureWithValves(p);
  const PlantNetwork plant = buildPlant(p, a);
  const HydraulicSolution h = solveHydraulics(p, plant, 1);
  ASSERT_TRUE(h.converged) << h.error;
  const std::vector<double> flows = lineFlowsOf(a, plant, h);
  for (std::size_t e = 0; e < plant.elements.size(); ++e) {
    const PlantElement& el = plant.elements[e];
    if (el.kind != ElementKind::Line) continue;
    const ArchLine& line = a.lines[el.archLine];
    const bool reversed = plant.nodes[el.from].archNode == line.b;
    EXPECT_NEAR(flows[el.archLine], (reversed ? -1 : 1) * h.flow_m3_per_s[e] * 60000.0, 1e-9) << el.label;
  }
}

TEST(LineFlows, NamesTheProblemInsteadOfThrowing) {
  const Project p = testing::modes1And3Project();
  Architecture a = testing::handArchitectureWithValves(p);
  const LineFlows wrongMode = lineFlowsInMode(p, a, 5);
  EXPECT_FALSE(wrongMode.ok);
  EXPECT_EQ(wrongMode.error, "mode index 5 is not a mode of the architecture");
  a.lines[0].b = 99;
  const LineFlows broken = lineFlowsInMode(p, a, 0);
  EXPECT_FALSE(broken.ok);
  EXPECT_NE(broken.error.find("/lines/0"), std::string::npos) << broken.error;
}

}  // namespace
}  // namespace tmsarch
