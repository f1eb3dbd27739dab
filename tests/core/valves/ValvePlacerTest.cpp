#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "core/model/Diagnostic.h"
#include "core/valves/ValvePlacer.h"
#include "core/valves/ValveProblem.h"
#include "core/valves/ValveSearch.h"
#include "tests/core/valves/HandArchitectures.h"

namespace tmsarch {
namespace {

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x];
  return x;
}

// Isolation and flow restriction (docs/method.md#conditions) written out the plain way, independent of ValveProblem:
// per mode, union-find over the open lines; an idle component lies on a loop when its two neighbours are joined without
// its own lines.
bool naiveFeasible(const Architecture& a, std::uint32_t valveMask) {
  const int nodes = static_cast<int>(a.nodes.size());
  for (const ModeRouting& m : a.modes) {
    std::vector<char> preserved(a.lines.size(), 0);
    std::vector<int> group(nodes, -1);
    for (std::size_t g = 0; g < m.groups.size(); ++g) {
      for (int l : m.groups[g].lines) preserved[l] = 1;
      for (int c : m.groups[g].components)
        for (int n = 0; n < nodes; ++n)
          if (a.nodes[n].kind == ArchNode::Kind::Component && a.nodes[n].component == c) group[n] = static_cast<int>(g);
    }
    auto open = [&](std::size_t l) { return !((valveMask >> l) & 1u) || preserved[l]; };
    auto unite = [&](int skipNode) {
      std::vector<int> parent(nodes);
      std::iota(parent.begin(), parent.end(), 0);
      for (std::size_t l = 0; l < a.lines.size(); ++l) {
        if (!open(l) || a.lines[l].a == skipNode || a.lines[l].b == skipNode) continue;
        parent[findRoot(parent, a.lines[l].a)] = findRoot(parent, a.lines[l].b);
      }
      return parent;
    };
    auto parent = unite(-1);
    std::vector<int> groupOfRoot(nodes, -1);
    for (int n = 0; n < nodes; ++n) {
      if (group[n] < 0) continue;
      int r = findRoot(parent, n);
      if (groupOfRoot[r] >= 0 && groupOfRoot[r] != group[n]) return false;
      groupOfRoot[r] = group[n];
    }
    for (int c = 0; c < nodes; ++c) {
      if (a.nodes[c].kind != ArchNode::Kind::Component || group[c] >= 0) continue;
      if (groupOfRoot[findRoot(parent, c)] < 0) continue;
      std::vector<int> ends;
      for (std::size_t l = 0; l < a.lines.size(); ++l)
        if (open(l) && (a.lines[l].a == c || a.lines[l].b == c))
          ends.push_back(a.lines[l].a == c ? a.lines[l].b : a.lines[l].a);
      if (ends.size() != 2) continue;
      auto without = unite(c);
      if (findRoot(without, ends[0]) == findRoot(without, ends[1])) return false;
    }
  }
  return true;
}

// Smallest feasible valve set size by trying every subset, -1 when none.
int bruteForceMinimum(const Architecture& a) {
  const std::uint32_t subsets = 1u << a.lines.size();
  int best = -1;
  for (std::uint32_t mask = 0; mask < subsets; ++mask) {
    const int size = std::popcount(mask);
    if (best >= 0 && size >= best) continue;
    if (naiveFeasible(a, mask)) best = size;
  }
  return best;
}

std::uint32_t maskOf(const Architecture& a) {
  std::uint32_t mask = 0;
  for (std::size_t l = 0; l < a.lines.size(); ++l)
    if (a.lines[l].valve) mask |= 1u << l;
  return mask;
}

TEST(ValvePlacer, HandArchitectureNeedsFourValvesAndModeThreeClosesLinesSixAndSeven) {
  const Project p = testing::modes1And3Project();
  Architecture a = testing::handArchitecture(p);
  ASSERT_EQ(bruteForceMinimum(a), 4);
  placeValves(p, a);
  EXPECT_EQ(std::count_if(a.lines.begin(), a.lines.end(), [](const ArchLine& l) { return l.valve; }), 4);
  EXPECT_TRUE(a.lines[6].valve);
  EXPECT_TRUE(a.lines[7].valve);
  EXPECT_EQ(a.modes[1].closedValves, (std::vector<int>{6, 7}));
  EXPECT_EQ(a.modes[0].closedValves.size(), 2u);
  EXPECT_TRUE(naiveFeasible(a, maskOf(a)));
  EXPECT_EQ(a.complexity.valves, 4);
  EXPECT_EQ(a.complexity.tJunctions, 6);
  EXPECT_EQ(a.complexity.crossJunctions, 0);
  EXPECT_EQ(a.complexity.factor, 10);
  EXPECT_EQ(a.complexity.lines, 16);
  EXPECT_DOUBLE_EQ(a.complexity.totalLineLength_m, 16.0);
}

TEST(ValvePlacer, EveryValveIsClosedExactlyWhereItIsNotPreserved) {
  const Project p = testing::modes1And3Project();
  Architecture a = testing::handArchitecture(p);
  placeValves(p, a);
  for (const ModeRouting& m : a.modes) {
    std::vector<int> expected;
    for (std::size_t l = 0; l < a.lines.size(); ++l) {
      bool preserved = false;
      for (const auto& g : m.groups) preserved |= std::count(g.lines.begin(), g.lines.end(), static_cast<int>(l)) > 0;
      if (a.lines[l].valve && !preserved) expected.push_back(static_cast<int>(l));
    }
    EXPECT_EQ(m.closedValves, expected) << "mode " << m.mode;
  }
}

TEST(ValvePlacer, RoutingThatJoinsGroupsByItselfIsAnInputErrorNamingTheMode) {
  const Project p = testing::modes1And3Project();
  Architecture a = testing::handArchitecture(p);
  a.modes[1].groups[1].lines.push_back(6);  // mode 3: {LCC,CAB} would keep the line to BAT's junction
  try {
    placeValves(p, a);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mode 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("share coolant"), std::string::npos) << e.what();
  }
}

// Random small architectures and routings: components hang between random
// junctions, a few extra junction lines, each mode labels components into up
// to two groups that preserve their components' lines and some extra lines.
struct RandomCase {
  Project project;
  Architecture arch;
};

RandomCase randomCase(std::mt19937& rng) {
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  RandomCase rc;
  const int components = uniform(2, 4), junctions = uniform(2, 4), modes = uniform(1, 3);
  for (int c = 0; c < components; ++c) {
    Component comp;
    comp.id = "C";
    comp.id += std::to_string(c);
    rc.project.components.push_back(comp);
  }
  for (int m = 0; m < modes; ++m) {
    Mode mode;
    mode.number = m + 1;
    rc.project.modes.push_back(mode);
  }
  Architecture& a = rc.arch;
  a.id = "random";
  for (int c = 0; c < components; ++c) a.nodes.push_back(ArchNode{ArchNode::Kind::Component, c});
  for (int j = 0; j < junctions; ++j) a.nodes.push_back(ArchNode{ArchNode::Kind::Junction, -1});
  for (int c = 0; c < components; ++c)
    for (int port = 0; port < 2; ++port)
      a.lines.push_back(ArchLine{c, components + uniform(0, junctions - 1), false, 1});
  const int extra = uniform(0, 4);
  for (int k = 0; k < extra; ++k) {
    int x = components + uniform(0, junctions - 1), y = components + uniform(0, junctions - 1);
    if (x != y) a.lines.push_back(ArchLine{x, y, false, 1});
  }
  for (int m = 0; m < modes; ++m) {
    ModeRouting r;
    r.mode = m + 1;
    const int groups = uniform(1, 2);
    r.groups.resize(groups);
    for (int c = 0; c < components; ++c) {
      int label = uniform(-1, groups - 1);
      if (label < 0) continue;
      r.groups[label].components.push_back(c);
      r.groups[label].lines.push_back(2 * c);
      r.groups[label].lines.push_back(2 * c + 1);
    }
    for (std::size_t l = 2 * components; l < a.lines.size(); ++l)
      if (uniform(0, 2) == 0) r.groups[uniform(0, groups - 1)].lines.push_back(static_cast<int>(l));
    for (auto& g : r.groups) std::sort(g.lines.begin(), g.lines.end());
    std::erase_if(r.groups, [](const GroupRouting& g) { return g.components.empty(); });
    a.modes.push_back(r);
  }
  return rc;
}

TEST(ValvePlacer, MatchesBruteForceOnRandomSmallArchitectures) {
  std::mt19937 rng(20261214);
  int feasibleCases = 0, withValves = 0;
  for (int trial = 0; trial < 400; ++trial) {
    RandomCase rc = randomCase(rng);
    const int best = bruteForceMinimum(rc.arch);
    Architecture placed = rc.arch;
    bool threw = false;
    try {
      placeValves(rc.project, placed);
    } catch (const InputError&) {
      threw = true;
    }
    ASSERT_EQ(threw, best < 0) << "trial " << trial;
    if (threw) continue;
    ++feasibleCases;
    const int count = std::popcount(maskOf(placed));
    withValves += count > 0;
    ASSERT_EQ(count, best) << "trial " << trial;
    ASSERT_TRUE(naiveFeasible(placed, maskOf(placed))) << "trial " << trial;
    // Both exact methods agree with the brute force.
    const ValveProblem problem = makeValveProblem(rc.project, rc.arch);
    for (auto method : {ValveSearchMethod::ImplicitHittingSet, ValveSearchMethod::WitnessBranchAndBound}) {
      const ValveSearchResult r = findMinimumValves(rc.project, problem, method);
      ASSERT_TRUE(r.feasible);
      std::uint32_t mask = 0;
      for (int l : r.valves) mask |= 1u << l;
      ASSERT_EQ(static_cast<int>(r.valves.size()), best) << "trial " << trial << " method " << static_cast<int>(method);
      ASSERT_TRUE(naiveFeasible(rc.arch, mask)) << "trial " << trial << " method " << static_cast<int>(method);
    }
  }
  // The generator must exercise the search, not only trivial cases.
  EXPECT_GT(feasibleCases, 100);
  EXPECT_GT(withValves, 50);
}

TEST(ValveSearch, FeasibilityIsMonotoneInTheValveSet) {
  const Project p = testing::modes1And3Project();
  const Architecture a = testing::handArchitecture(p);
  const ValveProblem problem = makeValveProblem(p, a);
  std::vector<char> valves(a.lines.size(), 0);
  for (int l : {6, 7, 8, 9}) valves[l] = 1;
  EXPECT_TRUE(isFeasibleValveSet(p, problem, valves));
  valves[12] = 1;
  EXPECT_TRUE(isFeasibleValveSet(p, problem, valves));
  valves[9] = 0;
  valves[12] = 0;
  EXPECT_FALSE(isFeasibleValveSet(p, problem, valves));  // DT/RAD2 loop joined to the group through line 9
}

}  // namespace
}  // namespace tmsarch
