#include <gtest/gtest.h>

#include "core/valves/ArchitectureComplexity.h"
#include "core/valves/MultiwayValves.h"
#include "tests/core/valves/HandArchitectures.h"

namespace tmsarch {
namespace {

TEST(MultiwayValves, BatteryJunctionsBecomeThreeWayDiverters) {
  const Project p = testing::modes1And3Project();
  const Architecture a = testing::handArchitectureWithValves(p);
  const MultiwayConsolidation merged = consolidateMultiwayValves(p, a);
  // JC (node 9) switches BAT between line 6 (mode 1) and line 8 (mode 3), JD between 7 and 9.
  ASSERT_EQ(merged.threeWay, 2);
  EXPECT_EQ(merged.fourWay, 0);
  EXPECT_EQ(merged.inlineAfterMerge, 0);
  EXPECT_EQ(merged.valves[0].junction, 9);
  EXPECT_EQ(merged.valves[0].lines, (std::vector<int>{6, 8}));
  EXPECT_EQ(merged.valves[0].common, (std::vector<int>{4}));
  EXPECT_EQ(merged.valves[1].junction, 10);
  EXPECT_EQ(merged.valves[1].lines, (std::vector<int>{7, 9}));

  const Complexity c = architectureComplexity(p, a);
  EXPECT_EQ(c.factor, 10);  // 4 valves + 6 T
  EXPECT_EQ(c.threeWayValves, 2);
  EXPECT_EQ(c.inlineValvesAfterMerge, 0);
  EXPECT_EQ(c.multiwayFactor, 6);  // each diverter replaces its T and two valves
}

TEST(MultiwayValves, DiverterNeedsAnOpenOutletInEveryMode) {
  const Project p = testing::modes1And3Project();
  Architecture a = testing::handArchitectureWithValves(p);
  a.modes[0].closedValves = {6, 8, 9};  // JC closes both outlets in mode 1: no diverter there
  const MultiwayConsolidation merged = consolidateMultiwayValves(p, a);
  EXPECT_EQ(merged.threeWay, 1);
  EXPECT_EQ(merged.inlineAfterMerge, 2);
  ASSERT_EQ(merged.valves.size(), 1u);
  EXPECT_EQ(merged.valves[0].junction, 10);
}

// Two pumped loops P1-A and P2-B that meet at the cross X (lines 0, 1 | 3, 4,
// all valved); mode 1 runs P1-A, mode 2 runs P2-B. With `sharedReturn` both
// loops also return through junction Y, so joining the idle loop's pair at X
// (what a rotary valve does) would put the idle components on a loop.
struct CrossCase {
  Project project;
  Architecture arch;
};

CrossCase crossCase(bool sharedReturn) {
  CrossCase cc;
  for (const char* id : {"P1", "A", "P2", "B"}) {
    Component c;
    c.id = id;
    if (id[0] == 'P') c.pump = PumpSpec{};
    cc.project.components.push_back(c);
  }
  for (int m = 1; m <= 2; ++m) cc.project.modes.push_back(Mode{m, "m", {}, {}});
  Architecture& a = cc.arch;
  a.id = "cross";
  for (int c = 0; c < 4; ++c) a.nodes.push_back(ArchNode{ArchNode::Kind::Component, c});
  a.nodes.push_back(ArchNode{ArchNode::Kind::Junction, -1});  // X = 4
  const int X = 4;
  auto line = [&](int x, int y, bool valve) { a.lines.push_back(ArchLine{x, y, valve, 1}); };
  line(0, X, true);  // 0 p
  line(1, X, true);  // 1 q
  line(2, X, true);  // 2 r
  line(3, X, true);  // 3 s
  if (!sharedReturn) {
    line(1, 0, false);  // 4 A-P1
    line(3, 2, false);  // 5 B-P2
    a.modes.push_back(ModeRouting{1, {GroupRouting{{0, 1}, 0, {0, 1, 4}}}, {2, 3}});
    a.modes.push_back(ModeRouting{2, {GroupRouting{{2, 3}, 2, {2, 3, 5}}}, {0, 1}});
  } else {
    a.nodes.push_back(ArchNode{ArchNode::Kind::Junction, -1});  // Y = 5
    line(1, 5, false);                                          // 4 A-Y
    line(5, 0, false);                                          // 5 Y-P1
    line(3, 5, false);                                          // 6 B-Y
    line(5, 2, false);                                          // 7 Y-P2
    a.modes.push_back(ModeRouting{1, {GroupRouting{{0, 1}, 0, {0, 1, 4, 5}}}, {2, 3}});
    a.modes.push_back(ModeRouting{2, {GroupRouting{{2, 3}, 2, {2, 3, 6, 7}}}, {0, 1}});
  }
  return cc;
}

TEST(MultiwayValves, CrossWithPairedPortsBecomesAFourWayRotaryValve) {
  const CrossCase cc = crossCase(false);
  const MultiwayConsolidation merged = consolidateMultiwayValves(cc.project, cc.arch);
  ASSERT_EQ(merged.fourWay, 1);
  EXPECT_EQ(merged.threeWay, 0);
  EXPECT_EQ(merged.inlineAfterMerge, 0);
  EXPECT_EQ(merged.valves[0].lines, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(merged.valves[0].partnerOfFirst, (std::vector<int>{1, 1}));  // pairing {pq|rs} in both modes
  const Complexity c = architectureComplexity(cc.project, cc.arch);
  EXPECT_EQ(c.crossJunctions, 1);
  EXPECT_EQ(c.factor, 5);
  EXPECT_EQ(c.multiwayFactor, 1);
}

TEST(MultiwayValves, RotaryValveIsRejectedWhenJoiningTheIdlePairMakesALoop) {
  const CrossCase cc = crossCase(true);
  const MultiwayConsolidation merged = consolidateMultiwayValves(cc.project, cc.arch);
  EXPECT_EQ(merged.fourWay, 0);
  EXPECT_EQ(merged.inlineAfterMerge, 4);
}

TEST(MultiwayValves, RotaryValveCannotJoinThreePorts) {
  CrossCase cc = crossCase(false);
  cc.arch.modes[0].closedValves = {2};  // mode 1 leaves p, q and s open at X
  const MultiwayConsolidation merged = consolidateMultiwayValves(cc.project, cc.arch);
  EXPECT_EQ(merged.fourWay, 0);
  EXPECT_EQ(merged.inlineAfterMerge, 4);
}

TEST(JunctionPieces, FewestCrossesAndTees) {
  EXPECT_EQ(junctionPieces(2).tees + junctionPieces(2).crosses, 0);
  EXPECT_EQ(junctionPieces(3).tees, 1);
  EXPECT_EQ(junctionPieces(3).crosses, 0);
  EXPECT_EQ(junctionPieces(4).tees, 0);
  EXPECT_EQ(junctionPieces(4).crosses, 1);
  EXPECT_EQ(junctionPieces(5).tees, 1);
  EXPECT_EQ(junctionPieces(5).crosses, 1);
  EXPECT_EQ(junctionPieces(6).tees, 0);
  EXPECT_EQ(junctionPieces(6).crosses, 2);
  EXPECT_EQ(junctionPieces(7).tees, 1);
  EXPECT_EQ(junctionPieces(7).crosses, 2);
}

}  // namespace
}  // namespace tmsarch
