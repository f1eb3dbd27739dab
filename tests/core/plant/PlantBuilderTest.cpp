#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "core/model/Diagnostic.h"
#include "core/plant/PlantBuilder.h"
#include "tests/core/valves/HandArchitectures.h"

namespace tmsarch {
namespace {

int elementOf(const PlantNetwork& plant, ElementKind kind, int key) {
  for (std::size_t e = 0; e < plant.elements.size(); ++e) {
    const PlantElement& el = plant.elements[e];
    if (el.kind != kind) continue;
    const int k = (kind == ElementKind::Line || kind == ElementKind::Valve) ? el.archLine : el.component;
    if (k == key) return static_cast<int>(e);
  }
  return -1;
}

const std::string& nodeLabel(const PlantNetwork& plant, int node) {
  return plant.nodes[node].label;
}

std::map<int, int> degreeOfNodes(const PlantNetwork& plant) {
  std::map<int, int> degree;
  for (const PlantElement& e : plant.elements) {
    ++degree[e.from];
    ++degree[e.to];
  }
  return degree;
}

TEST(PlantBuilder, HandArchitectureHasEveryElementAndPerModeState) {
  const Project p = testing::modes1And3Project();
  const Architecture a = testing::handArchitectureWithValves(p);
  const PlantNetwork plant = buildPlant(p, a);
  // 7 components with two ports, 4 pump joints, 6 Ts, 4 valve joints.
  EXPECT_EQ(plant.nodes.size(), 7u * 2 + 4 + 6 + 4);
  EXPECT_EQ(std::count_if(plant.nodes.begin(), plant.nodes.end(),
                          [](const PlantNode& n) { return n.kind == PlantNodeKind::TJunction; }),
            6);
  // 7 components, 4 pumps, 16 lines, 4 valves.
  EXPECT_EQ(plant.elements.size(), 7u + 4 + 16 + 4);
  ASSERT_EQ(plant.modes.size(), 2u);

  const PlantMode& m1 = plant.modes[0];
  EXPECT_EQ(m1.mode, 1);
  for (std::size_t e = 0; e < plant.elements.size(); ++e) {
    const PlantElement& el = plant.elements[e];
    const bool closed = el.kind == ElementKind::Valve && (el.archLine == 8 || el.archLine == 9);
    EXPECT_EQ(m1.open[e], !closed) << el.label;
  }
  std::vector<int> pumps = m1.activePumps;
  std::sort(pumps.begin(), pumps.end());
  std::vector<int> expected = {elementOf(plant, ElementKind::Pump, p.componentIndex("LCC")),
                               elementOf(plant, ElementKind::Pump, p.componentIndex("CHL"))};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(pumps, expected);
  EXPECT_EQ(m1.groupOfComponent, (std::vector<int>{0, 1, 0, 0, -1, 1, -1}));  // LCC CHL CAB BAT DT RAD1 RAD2
  EXPECT_EQ(plant.modes[1].groupOfComponent, (std::vector<int>{1, 2, 1, 0, 0, 2, 0}));
  ASSERT_EQ(plant.modes[1].activePumps.size(), 3u);
  EXPECT_EQ(plant.modes[1].activePumps[0], elementOf(plant, ElementKind::Pump, p.componentIndex("RAD2")));
  EXPECT_EQ(plant.complexity.factor, 10);
}

TEST(PlantBuilder, PumpsSitOnTheLibrarySideAndPushFromPortAToPortB) {
  const Project p = testing::modes1And3Project();
  const PlantNetwork plant = buildPlant(p, testing::handArchitectureWithValves(p));
  const int lcc = p.componentIndex("LCC"), chl = p.componentIndex("CHL");
  const PlantElement& lccDevice = plant.elements[elementOf(plant, ElementKind::Component, lcc)];
  const PlantElement& lccPump = plant.elements[elementOf(plant, ElementKind::Pump, lcc)];
  // LCC: pump at the outlet: LCC.a -> LCC -> joint -> pump -> LCC.b
  EXPECT_EQ(nodeLabel(plant, lccDevice.from), "LCC.a");
  EXPECT_EQ(lccDevice.to, lccPump.from);
  EXPECT_EQ(nodeLabel(plant, lccPump.to), "LCC.b");
  EXPECT_EQ(lccPump.label, "P:LCC");
  // CHL: pump at the inlet: CHL.a -> pump -> joint -> CHL -> CHL.b
  const PlantElement& chlDevice = plant.elements[elementOf(plant, ElementKind::Component, chl)];
  const PlantElement& chlPump = plant.elements[elementOf(plant, ElementKind::Pump, chl)];
  EXPECT_EQ(nodeLabel(plant, chlPump.from), "CHL.a");
  EXPECT_EQ(chlPump.to, chlDevice.from);
  EXPECT_EQ(nodeLabel(plant, chlDevice.to), "CHL.b");
}

TEST(PlantBuilder, LinesFollowTheDrivingPumpsCirculation) {
  const Project p = testing::modes1And3Project();
  const PlantNetwork plant = buildPlant(p, testing::handArchitectureWithValves(p));
  // Mode 1, pump LCC: out of LCC.b (line 1) to JB, through CAB (lines 2, 3) to JA, back into LCC.a (line 0).
  const PlantElement& l1 = plant.elements[elementOf(plant, ElementKind::Line, 1)];
  const PlantElement& l0 = plant.elements[elementOf(plant, ElementKind::Line, 0)];
  const PlantElement& l2 = plant.elements[elementOf(plant, ElementKind::Line, 2)];
  const PlantElement& l3 = plant.elements[elementOf(plant, ElementKind::Line, 3)];
  EXPECT_EQ(nodeLabel(plant, l1.from), "LCC.b");
  EXPECT_EQ(nodeLabel(plant, l0.to), "LCC.a");
  EXPECT_EQ(l1.to, l2.from);  // JB
  EXPECT_EQ(nodeLabel(plant, l2.to), "CAB.a");
  EXPECT_EQ(nodeLabel(plant, l3.from), "CAB.b");
  EXPECT_EQ(l3.to, l0.from);  // JA
  // A valved line is a line then a valve in series, labelled by valve number.
  const PlantElement& v6 = plant.elements[elementOf(plant, ElementKind::Valve, 6)];
  const PlantElement& l6 = plant.elements[elementOf(plant, ElementKind::Line, 6)];
  EXPECT_EQ(l6.to, v6.from);
  EXPECT_EQ(v6.label, "V1");
  EXPECT_EQ(plant.nodes[v6.from].kind, PlantNodeKind::Joint);
}

TEST(PlantBuilder, FittingLossIsSplitOverTheBranchesOfEachPiece) {
  const Project p = testing::modes1And3Project();
  const PlantNetwork plant = buildPlant(p, testing::handArchitectureWithValves(p));
  const double kT = p.parameters.losses.t_junction;
  EXPECT_DOUBLE_EQ(plant.elements[elementOf(plant, ElementKind::Line, 0)].fittingK, 0.5 * kT);  // LCC - JA
  EXPECT_DOUBLE_EQ(plant.elements[elementOf(plant, ElementKind::Line, 6)].fittingK, kT);        // JC - JB
  EXPECT_DOUBLE_EQ(plant.elements[elementOf(plant, ElementKind::Line, 14)].fittingK, 0.0);      // RAD1 - CHL
}

// Five plain components between two junctions of degree 5.
struct StarCase {
  Project project;
  Architecture arch;
};
StarCase starCase(int spokes) {
  StarCase s;
  for (int c = 0; c < spokes; ++c) {
    Component comp;
    comp.id = "C";
    comp.id += std::to_string(c);
    s.project.components.push_back(comp);
  }
  for (int c = 0; c < spokes; ++c) s.arch.nodes.push_back(ArchNode{ArchNode::Kind::Component, c});
  s.arch.nodes.push_back(ArchNode{ArchNode::Kind::Junction, -1});
  s.arch.nodes.push_back(ArchNode{ArchNode::Kind::Junction, -1});
  for (int c = 0; c < spokes; ++c) {
    s.arch.lines.push_back(ArchLine{c, spokes, false, 1});
    s.arch.lines.push_back(ArchLine{c, spokes + 1, false, 1});
  }
  return s;
}

TEST(PlantBuilder, JunctionsAboveDegreeFourBecomeChainsOfCrossesAndTees) {
  for (int d : {5, 6, 7}) {
    const StarCase s = starCase(d);
    const PlantNetwork plant = buildPlant(s.project, s.arch);
    const auto tees = std::count_if(plant.nodes.begin(), plant.nodes.end(),
                                    [](const PlantNode& n) { return n.kind == PlantNodeKind::TJunction; });
    const auto crosses = std::count_if(plant.nodes.begin(), plant.nodes.end(),
                                       [](const PlantNode& n) { return n.kind == PlantNodeKind::CrossJunction; });
    const auto connectors = std::count_if(plant.elements.begin(), plant.elements.end(),
                                          [](const PlantElement& e) { return e.kind == ElementKind::Connector; });
    EXPECT_EQ(tees, 2 * ((d - 2) % 2)) << "degree " << d;
    EXPECT_EQ(crosses, 2 * ((d - 2) / 2)) << "degree " << d;
    EXPECT_EQ(connectors, 2 * ((d - 2) % 2 + (d - 2) / 2 - 1)) << "degree " << d;
    // Every piece uses all its ports: 3 for a T, 4 for a cross.
    const auto degree = degreeOfNodes(plant);
    for (std::size_t n = 0; n < plant.nodes.size(); ++n) {
      if (plant.nodes[n].kind == PlantNodeKind::TJunction) {
        EXPECT_EQ(degree.at(static_cast<int>(n)), 3);
      }
      if (plant.nodes[n].kind == PlantNodeKind::CrossJunction) {
        EXPECT_EQ(degree.at(static_cast<int>(n)), 4);
      }
    }
    EXPECT_EQ(plant.complexity.tJunctions, tees);
    EXPECT_EQ(plant.complexity.crossJunctions, crosses);
  }
}

TEST(PlantBuilder, DegreeTwoJunctionOfHandInputIsAJointAndNoPiece) {
  StarCase s = starCase(3);
  // Split line C0 - J(3) by a degree-2 junction.
  s.arch.nodes.push_back(ArchNode{ArchNode::Kind::Junction, -1});
  const int mid = static_cast<int>(s.arch.nodes.size()) - 1;
  s.arch.lines[0].b = mid;
  s.arch.lines.push_back(ArchLine{mid, 3, false, 1});
  const PlantNetwork plant = buildPlant(s.project, s.arch);
  int joints = 0;
  for (const PlantNode& n : plant.nodes)
    if (n.archNode == mid) {
      EXPECT_EQ(n.kind, PlantNodeKind::Joint);
      ++joints;
    }
  EXPECT_EQ(joints, 1);
  EXPECT_EQ(plant.complexity.tJunctions, 2);
  EXPECT_EQ(plant.complexity.lines, 7);
}

TEST(PlantBuilder, ComponentOfDegreeThreeIsRejectedWithItsName) {
  const Project p = testing::modes1And3Project();
  Architecture a = testing::handArchitectureWithValves(p);
  a.lines.push_back(ArchLine{p.componentIndex("CAB"), 7, false, 1});
  try {
    buildPlant(p, a);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("CAB has 3 lines"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tmsarch
