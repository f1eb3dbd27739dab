#include <gtest/gtest.h>

#include <algorithm>

#include "core/hydraulics/FlowCheckedValves.h"
#include "core/valves/ValvePlacer.h"
#include "core/verify/Verifier.h"
#include "tests/core/valves/HandArchitectures.h"

namespace tmsarch {
namespace {

// A Wheatstone bridge (docs/method.md#valve-placement, flow check): pump
// component P between J1 and J2; two equal paths J1-J3-J2 (lines 1, 6) and
// J1-J4-J2 (lines 7, 4); component A is the bridge J3-A-J4 (lines 2, 3).
// One mode, one group {P,A} driven by P, routed along P-J1-J3-A-J4-J2-P
// (lines 0-5). With one group and no idle component isolation and flow
// restriction hold without any valve, so the minimum valve set is empty; but
// the bridge is symmetric (swap J3 and J4, turn A around), so J3 and J4 sit
// at the same pressure and A carries no flow. Closing either diagonal line
// (6 or 7) breaks the symmetry: with line 6 closed, J3 is fed only through
// line 1 and drains only through A. Both repair the mode; the rule takes the
// lower line id, 6.
class Bridge : public ::testing::Test {
 protected:
  void SetUp() override {
    project.name = "bridge";
    project.components.push_back(component("P", true));
    project.components.push_back(component("A", false));
    project.pumpPriority = {"P"};
    Mode mode;
    mode.number = 1;
    mode.name = "P serves A";
    mode.edges = {HeatTransfer{0, 1}};
    project.modes = {mode};

    arch.id = "bridge";
    arch.nodes = {ArchNode{ArchNode::Kind::Component, 0}, ArchNode{ArchNode::Kind::Component, 1}};
    for (int j = 0; j < 4; ++j) arch.nodes.push_back(ArchNode{ArchNode::Kind::Junction, -1});
    const int P = 0, A = 1, J1 = 2, J2 = 3, J3 = 4, J4 = 5;
    for (auto [x, y] : {std::pair{P, J1}, {J1, J3}, {J3, A}, {A, J4}, {J4, J2}, {J2, P}, {J3, J2}, {J1, J4}})
      arch.lines.push_back(ArchLine{x, y, false, 1.0});
    ModeRouting routing;
    routing.mode = 1;
    routing.groups.push_back(GroupRouting{{0, 1}, 0, {0, 1, 2, 3, 4, 5}});
    arch.modes = {routing};
  }
  static Component component(const std::string& id, bool pumped) {
    Component c;
    c.id = id;
    c.name = id;
    c.kind = ComponentKind::HeatSource;
    c.params["dp_nominal_kPa"] = 8;
    c.params["flow_nominal_Lpm"] = 20;
    if (pumped) c.pump = PumpSpec{PumpSide::Outlet, 60, 60, 0.4};
    return c;
  }
  std::vector<int> valves() const {
    std::vector<int> out;
    for (std::size_t l = 0; l < arch.lines.size(); ++l)
      if (arch.lines[l].valve) out.push_back(static_cast<int>(l));
    return out;
  }
  Project project;
  Architecture arch;
};

TEST_F(Bridge, TheMinimumValveSetIsEmptyAndStarvesTheBridgeComponent) {
  placeValves(project, arch);
  EXPECT_TRUE(valves().empty());
  const auto starved = starvedComponents(project, arch);
  ASSERT_EQ(starved.size(), 1u);
  EXPECT_EQ(starved[0].mode, 1);
  EXPECT_EQ(starved[0].component, 1);
  EXPECT_NEAR(starved[0].flow_Lpm, 0.0, 1e-9);
  EXPECT_EQ(starved[0].reason.rfind("mode 1: A of group {P,A} carries no flow (", 0), 0u) << starved[0].reason;
  const VerificationReport report = verifyArchitecture(project, arch);
  ASSERT_EQ(report.issues.size(), 1u);
  EXPECT_NE(report.issues[0].reason.find("A of group {P,A} carries no flow"), std::string::npos);
}

TEST_F(Bridge, TheFlowCheckAddsOneValveOnLineSixClosedInModeOne) {
  placeValvesWithFlowCheck(project, arch);
  EXPECT_EQ(valves(), (std::vector<int>{6}));
  EXPECT_EQ(arch.modes[0].closedValves, (std::vector<int>{6}));
  EXPECT_EQ(arch.complexity.valves, 1);
  EXPECT_EQ(arch.complexity.tJunctions, 4);
  EXPECT_EQ(arch.complexity.factor, 5);
  EXPECT_TRUE(starvedComponents(project, arch).empty());
  const VerificationReport report = verifyArchitecture(project, arch);
  EXPECT_TRUE(report.ok()) << (report.issues.empty() ? "" : report.issues[0].reason);
}

TEST_F(Bridge, WithBothDiagonalsPreservedNoLineCanBeClosedAndTheArchitectureIsRejectedWithTheReason) {
  arch.modes[0].groups[0].lines = {0, 1, 2, 3, 4, 5, 6, 7};
  try {
    placeValvesWithFlowCheck(project, arch);
    FAIL() << "expected FlowStarvationError";
  } catch (const FlowStarvationError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("mode 1: A of group {P,A} carries no flow (", 0), 0u) << what;
    EXPECT_NE(what.find(") even with every closable line closed"), std::string::npos) << what;
    EXPECT_EQ(what.find("bridge"), std::string::npos) << "the reason must not name the architecture: " << what;
  }
}

// Where nothing starves, the flow check keeps the minimum exactly.
TEST(FlowCheckedValves, KeepsTheMinimumWhenEveryGroupComponentCarriesFlow) {
  const Project p = testing::modes1And3Project();
  Architecture minimum = testing::handArchitecture(p);
  Architecture checked = minimum;
  placeValves(p, minimum);
  placeValvesWithFlowCheck(p, checked);
  EXPECT_TRUE(starvedComponents(p, minimum).empty());
  EXPECT_EQ(checked.lines, minimum.lines);
  EXPECT_EQ(checked.modes, minimum.modes);
  EXPECT_EQ(checked.complexity, minimum.complexity);
  EXPECT_EQ(checked.complexity.valves, 4);
}

}  // namespace
}  // namespace tmsarch
