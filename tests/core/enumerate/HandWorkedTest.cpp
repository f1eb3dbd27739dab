// Small cases worked by hand; the expected structures are derived in the
// comments (junction ids: component c has ports 2c and 2c+1).
#include <gtest/gtest.h>

#include <set>

#include "core/enumerate/Enumerator.h"
#include "core/model/ProjectFile.h"
#include "tests/core/enumerate/EnumerateTestSupport.h"

namespace tmsarch {
namespace {

using test::withModes;

int componentIndex(const Project& p, const char* id) {
  return p.componentIndex(id);
}

// Mode 5 alone: {LCC, CAB} and {CHL, RAD1}. Each group needs its two ports
// joined pairwise to the other component's ports (2 new lines); every port
// junction ends with degree 2 and is removed, leaving two double lines
// LCC=CAB and RAD1=CHL and three unused components.
TEST(HandWorked, ModeFiveAloneGivesTwoDoubleLoops) {
  const Project p = withModes(defaultProject(), {5});
  EnumerationOptions o;
  o.sequences = 20;
  o.threads = 1;
  for (auto policy : {BranchPolicy::First, BranchPolicy::Random, BranchPolicy::All}) {
    o.policy = policy;
    auto r = enumerateArchitectures(p, o);
    ASSERT_EQ(r.architectures.size(), 1u) << policyName(policy);
    const Architecture& a = r.architectures[0];
    EXPECT_EQ(test::junctionCount(a), 0);
    EXPECT_EQ(a.lines.size(), 4u);
    EXPECT_EQ(a.nodes.size(), 7u);
    std::multiset<std::pair<int, int>> pairs;
    for (const auto& l : a.lines)
      pairs.insert({std::min(a.nodes[l.a].component, a.nodes[l.b].component),
                    std::max(a.nodes[l.a].component, a.nodes[l.b].component)});
    const int lcc = componentIndex(p, "LCC"), cab = componentIndex(p, "CAB");
    const int chl = componentIndex(p, "CHL"), rad1 = componentIndex(p, "RAD1");
    EXPECT_EQ(pairs.count({std::min(lcc, cab), std::max(lcc, cab)}), 2u);
    EXPECT_EQ(pairs.count({std::min(chl, rad1), std::max(chl, rad1)}), 2u);
    EXPECT_EQ(a.complexity.tJunctions + a.complexity.crossJunctions, 0);
    ASSERT_EQ(a.modes.size(), 1u);
    ASSERT_EQ(a.modes[0].groups.size(), 2u);
    EXPECT_EQ(a.modes[0].groups[0].lines.size(), 2u);  // the LCC=CAB double line
    EXPECT_EQ(a.modes[0].groups[1].lines.size(), 2u);
    EXPECT_EQ(a.modes[0].groups[0].pump, lcc);
    EXPECT_EQ(a.modes[0].groups[1].pump, chl);
  }
}

// Modes 5 and 12 close the ring LCC-CAB-CHL-RAD1-LCC, each neighbouring pair
// joined port to port by two lines. Every port junction gets degree 3 (its
// component and two lines): 8 junctions, 16 lines, 8 T-junctions. The 8
// junction-to-junction lines form either two 4-cycles (a-ports and b-ports
// apart: the cube) or one 8-cycle (an odd number of crossed pairings: the
// Moebius ladder), so exactly two architectures exist. Policy `first` joins
// a-ports to a-ports everywhere: the cube.
TEST(HandWorked, ModesFiveAndTwelveGiveCubeAndMoebiusLadder) {
  const Project p = withModes(defaultProject(), {5, 12});
  EnumerationOptions o;
  o.threads = 1;
  o.exhaustive = true;
  o.policy = BranchPolicy::All;
  auto all = enumerateArchitectures(p, o);
  EXPECT_TRUE(all.completed);
  ASSERT_EQ(all.architectures.size(), 2u);
  std::set<std::vector<int>> shapes;
  for (const auto& a : all.architectures) {
    EXPECT_EQ(test::junctionCount(a), 8);
    EXPECT_EQ(a.lines.size(), 16u);
    EXPECT_EQ(a.complexity.tJunctions, 8);
    EXPECT_EQ(a.complexity.crossJunctions, 0);
    shapes.insert(test::junctionLineComponentSizes(a));
  }
  EXPECT_EQ(shapes, (std::set<std::vector<int>>{{4, 4}, {8}}));

  auto first = architectureFromSequence(p, {5, 12}, BranchPolicy::First);
  EXPECT_EQ(test::junctionLineComponentSizes(first), (std::vector<int>{4, 4}));
  auto reversed = architectureFromSequence(p, {12, 5}, BranchPolicy::First);
  EXPECT_EQ(reversed.canonicalForm, first.canonicalForm);

  o.exhaustive = false;
  o.policy = BranchPolicy::Random;
  o.sequences = 60;
  auto sampled = enumerateArchitectures(p, o);
  EXPECT_EQ(sampled.architectures.size(), 2u);  // each draw is a fair coin per pairing
  // Step curve: unique 1 from the first sequence, 2 from the first Moebius
  // ladder (k > 1) on, held to the last sequence.
  ASSERT_EQ(sampled.discovery.size(), 4u);
  EXPECT_EQ(sampled.discovery[0].explored, 1);
  EXPECT_EQ(sampled.discovery[0].unique, 1);
  EXPECT_EQ(sampled.discovery[1].unique, 1);
  EXPECT_EQ(sampled.discovery[2].unique, 2);
  EXPECT_EQ(sampled.discovery[2].explored, sampled.discovery[1].explored + 1);
  EXPECT_EQ(sampled.discovery[3].explored, 60);
  EXPECT_EQ(sampled.discovery[3].unique, 2);
}

// Mode 1 alone: LCC->CAB then LCC->BAT (group {LCC, CAB, BAT}, hub LCC), and
// RAD1->CHL. The first loop LCC=CAB is two lines; BAT then attaches to two
// of the four ports of that loop with two new lines, at ports on either side
// of LCC (theta: LCC, CAB, BAT as three parallel branches between two
// junctions) or at the two ends of one line (theta with branches: a bare
// line, BAT, and LCC in series with CAB). Plus the RAD1=CHL double line.
TEST(HandWorked, ModeOneGivesTwoThetaShapes) {
  const Project p = withModes(defaultProject(), {1});
  EnumerationOptions o;
  o.threads = 1;
  o.exhaustive = true;
  o.policy = BranchPolicy::All;
  auto r = enumerateArchitectures(p, o);
  ASSERT_EQ(r.architectures.size(), 2u);
  const int lcc = componentIndex(p, "LCC");
  int bareLines = 0;
  for (const auto& a : r.architectures) {
    EXPECT_EQ(test::junctionCount(a), 2);
    EXPECT_EQ(a.lines.size(), 8u);  // 6 in the theta, 2 in RAD1=CHL
    EXPECT_EQ(a.complexity.tJunctions, 2);
    for (const auto& l : a.lines)
      if (a.nodes[l.a].kind == ArchNode::Kind::Junction && a.nodes[l.b].kind == ArchNode::Kind::Junction) ++bareLines;
    EXPECT_EQ(test::componentDegree(a, lcc), 2);
  }
  EXPECT_EQ(bareLines, 1);  // only the second shape has a junction-to-junction line
  auto first = architectureFromSequence(p, {1}, BranchPolicy::First);
  // first: LCC.a-CAB.a, LCC.b-CAB.b, then the smallest pair LCC.a-BAT.a, LCC.b-BAT.b.
  EXPECT_EQ(test::junctionLineComponentSizes(first), (std::vector<int>{1, 1}));
}

// The custom four-component project: mode {P->X, P->Y}; Q takes part in no
// mode and is left without lines. Same two theta shapes as above.
TEST(HandWorked, FourComponentProject) {
  const Project p = test::fourComponentProject();
  EnumerationOptions o;
  o.threads = 1;
  o.exhaustive = true;
  o.policy = BranchPolicy::All;
  auto r = enumerateArchitectures(p, o);
  ASSERT_EQ(r.architectures.size(), 2u);
  for (const auto& a : r.architectures) {
    EXPECT_EQ(a.nodes.size(), 6u);  // P, X, Y, Q and two junctions
    EXPECT_EQ(a.lines.size(), 6u);
    EXPECT_EQ(test::componentDegree(a, 3), 0);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(test::componentDegree(a, c), 2);
    EXPECT_TRUE(test::routingProblems(p, a).empty());
  }
  auto first = architectureFromSequence(p, {1}, BranchPolicy::First);
  // Lines P.a-X.a, P.b-X.b, then P.a-Y.a, P.b-Y.b: junctions P.a and P.b of
  // degree 3 with the branches P, X, Y between them.
  ASSERT_EQ(test::junctionCount(first), 2);
  int junctionToJunction = 0;
  for (const auto& l : first.lines)
    junctionToJunction +=
        first.nodes[l.a].kind == ArchNode::Kind::Junction && first.nodes[l.b].kind == ArchNode::Kind::Junction;
  EXPECT_EQ(junctionToJunction, 0);
  ASSERT_EQ(first.modes.size(), 1u);
  ASSERT_EQ(first.modes[0].groups.size(), 1u);
  EXPECT_EQ(first.modes[0].groups[0].lines.size(), 6u);  // both loops preserved
  EXPECT_EQ(first.modes[0].groups[0].pump, 0);
}

// Every reduced line here holds at most one junction-to-junction line (all
// junctions are port junctions), so each is one default line long.
TEST(HandWorked, LineLengthsFollowTheProjectDefault) {
  Project p = test::fourComponentProject();
  p.parameters.lines.length_m = 2.5;
  auto a = architectureFromSequence(p, {1}, BranchPolicy::First);
  for (const auto& l : a.lines) EXPECT_DOUBLE_EQ(l.length_m, 2.5);
  EXPECT_DOUBLE_EQ(a.complexity.totalLineLength_m, 2.5 * 6);
  EXPECT_EQ(a.complexity.lines, 6);
  EXPECT_EQ(a.complexity.tJunctions, 2);
  EXPECT_EQ(a.complexity.factor, 2);  // no valves placed yet
}

}  // namespace
}  // namespace tmsarch
