#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "core/model/ModeAnalysis.h"
#include "core/model/ProjectFile.h"

namespace tmsarch {
namespace {

using IdSet = std::set<std::string>;

struct ExpectedGroup {
  IdSet components;
  std::string pump;
};

struct ExpectedMode {
  int number;
  std::vector<ExpectedGroup> groups;  // in processing order (docs/method.md#enumeration: larger first, then by ids)
  IdSet idle;
};

// Table 1 of the paper (docs/method.md#modes-and-groups), worked out by hand: the weakly connected
// parts of each constraint graph, the pumped hub of each (CHL before LCC
// before RAD2 before DT when several qualify), and the components left out.
const std::vector<ExpectedMode> kDefaultModes = {
    {1, {{{"LCC", "CAB", "BAT"}, "LCC"}, {{"RAD1", "CHL"}, "CHL"}}, {"DT", "RAD2"}},
    {2, {{{"DT", "BAT"}, "DT"}, {{"LCC", "CAB"}, "LCC"}, {{"RAD1", "CHL"}, "CHL"}}, {"RAD2"}},
    {3, {{{"DT", "RAD2", "BAT"}, "RAD2"}, {{"LCC", "CAB"}, "LCC"}, {{"RAD1", "CHL"}, "CHL"}}, {}},
    {4, {{{"BAT", "RAD2"}, "RAD2"}, {{"LCC", "CAB"}, "LCC"}, {{"RAD1", "CHL"}, "CHL"}}, {"DT"}},
    {5, {{{"LCC", "CAB"}, "LCC"}, {{"RAD1", "CHL"}, "CHL"}}, {"BAT", "DT", "RAD2"}},
    {6, {{{"LCC", "CAB"}, "LCC"}, {{"DT", "CHL"}, "CHL"}}, {"BAT", "RAD1", "RAD2"}},
    {7, {{{"LCC", "BAT"}, "LCC"}, {{"RAD1", "CHL"}, "CHL"}}, {"CAB", "DT", "RAD2"}},
    {8, {{{"BAT", "DT", "RAD2"}, "RAD2"}, {{"CAB", "CHL"}, "CHL"}, {{"LCC", "RAD1"}, "LCC"}}, {}},
    {9, {{{"CHL", "CAB", "BAT"}, "CHL"}, {{"DT", "RAD2"}, "RAD2"}, {{"LCC", "RAD1"}, "LCC"}}, {}},
    {10, {{{"BAT", "RAD2"}, "RAD2"}, {{"CAB", "CHL"}, "CHL"}, {{"LCC", "RAD1"}, "LCC"}}, {"DT"}},
    {11, {{{"CHL", "CAB", "BAT"}, "CHL"}, {{"LCC", "RAD1"}, "LCC"}}, {"DT", "RAD2"}},
    {12, {{{"CAB", "CHL"}, "CHL"}, {{"LCC", "RAD1"}, "LCC"}}, {"BAT", "DT", "RAD2"}},
    {13, {{{"CAB", "CHL"}, "CHL"}, {{"DT", "RAD2"}, "RAD2"}, {{"LCC", "RAD1"}, "LCC"}}, {"BAT"}},
};

IdSet ids(const Project& p, const std::vector<int>& components) {
  IdSet out;
  for (int c : components) out.insert(p.components[c].id);
  return out;
}

int index(const Project& p, const char* id) {
  int i = p.componentIndex(id);
  EXPECT_GE(i, 0) << id;
  return i;
}

TEST(ModeAnalysis, DefaultModesMatchTheHandWorkedTable) {
  const Project& p = defaultProject();
  auto analyses = analyzeModes(p);
  ASSERT_EQ(analyses.size(), kDefaultModes.size());
  for (std::size_t m = 0; m < kDefaultModes.size(); ++m) {
    const auto& want = kDefaultModes[m];
    const auto& got = analyses[m];
    SCOPED_TRACE("mode " + std::to_string(want.number));
    EXPECT_EQ(p.modes[m].number, want.number);
    EXPECT_EQ(got.modeIndex, int(m));
    ASSERT_EQ(got.groups.size(), want.groups.size());
    for (std::size_t g = 0; g < want.groups.size(); ++g) {
      EXPECT_EQ(ids(p, got.groups[g].components), want.groups[g].components) << "group " << g;
      ASSERT_GE(got.groups[g].drivingPump, 0);
      EXPECT_EQ(p.components[got.groups[g].drivingPump].id, want.groups[g].pump) << "group " << g;
    }
    EXPECT_EQ(ids(p, got.idle), want.idle);
    // groupOf agrees with the groups and the idle list.
    ASSERT_EQ(got.groupOf.size(), p.components.size());
    for (std::size_t c = 0; c < p.components.size(); ++c) {
      int g = got.groupOf[c];
      if (g < 0)
        EXPECT_TRUE(want.idle.count(p.components[c].id));
      else
        EXPECT_TRUE(want.groups[g].components.count(p.components[c].id));
    }
  }
}

TEST(ModeAnalysis, GroupEdgesAreTheModesEdgesInInputOrder) {
  const Project& p = defaultProject();
  // Mode 3: LCC->CAB (0), DT->RAD2 (1), BAT->RAD2 (2), RAD1->CHL (3).
  auto a = analyzeMode(p, p.modeIndex(3), nullptr);
  ASSERT_EQ(a.groups.size(), 3u);
  EXPECT_EQ(a.groups[0].edges, (std::vector<int>{1, 2}));
  EXPECT_EQ(a.groups[1].edges, (std::vector<int>{0}));
  EXPECT_EQ(a.groups[2].edges, (std::vector<int>{3}));
  // Components of a group are sorted by library index (LCC CHL CAB BAT DT RAD1 RAD2).
  EXPECT_EQ(a.groups[0].components, (std::vector<int>{index(p, "BAT"), index(p, "DT"), index(p, "RAD2")}));
}

TEST(ModeAnalysis, AllowedSetsOfModes3And9ByHand) {
  const Project& p = defaultProject();
  auto allowed = [&](int mode) {
    std::vector<IdSet> out;
    for (const auto& a : analyzeMode(p, p.modeIndex(mode), nullptr).allowed) out.push_back(ids(p, a));
    return out;
  };
  // Mode 3: LCC->CAB, DT->RAD2, BAT->RAD2, RAD1->CHL.
  EXPECT_EQ(allowed(3),
            (std::vector<IdSet>{{"LCC", "CAB"}, {"DT", "RAD2", "BAT"}, {"BAT", "RAD2", "DT"}, {"RAD1", "CHL"}}));
  // Mode 9: LCC->RAD1, CAB->CHL, BAT->CHL, DT->RAD2.
  EXPECT_EQ(allowed(9),
            (std::vector<IdSet>{{"LCC", "RAD1"}, {"CAB", "CHL", "BAT"}, {"BAT", "CHL", "CAB"}, {"DT", "RAD2"}}));
}

Project chainProject() {
  // A chain CHL -> CAB -> BAT -> DT: the allowed set of an edge reaches one
  // step beyond its ends, so it is smaller than the group.
  Project p = defaultProject();
  Mode m;
  m.number = 50;
  const int chl = p.componentIndex("CHL"), cab = p.componentIndex("CAB"), bat = p.componentIndex("BAT"),
            dt = p.componentIndex("DT");
  m.edges = {{cab, chl}, {bat, cab}, {dt, bat}};
  p.modes = {m};
  return p;
}

TEST(ModeAnalysis, AllowedSetReachesOneNeighbourBeyondEachEnd) {
  Project p = chainProject();
  std::vector<Diagnostic> problems;
  auto a = analyzeMode(p, 0, &problems);
  ASSERT_EQ(a.allowed.size(), 3u);
  EXPECT_EQ(ids(p, a.allowed[0]), (IdSet{"CAB", "CHL", "BAT"}));
  EXPECT_EQ(ids(p, a.allowed[1]), (IdSet{"BAT", "CAB", "CHL", "DT"}));
  EXPECT_EQ(ids(p, a.allowed[2]), (IdSet{"DT", "BAT", "CAB"}));
  // One group of four; CHL is on the first edge only and DT on the last only.
  ASSERT_EQ(a.groups.size(), 1u);
  EXPECT_EQ(a.groups[0].drivingPump, -1);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].where, "/modes/0/edges");
  EXPECT_NE(problems[0].message.find("has no pumped component that is an end of every one"), std::string::npos)
      << problems[0].message;
  EXPECT_EQ(ids(p, a.idle), (IdSet{"LCC", "RAD1", "RAD2"}));
}

TEST(ModeAnalysis, GroupWithoutAnyPumpIsAProblem) {
  Project p = defaultProject();
  Mode m;
  m.number = 60;
  m.edges = {{p.componentIndex("BAT"), p.componentIndex("RAD1")}};
  p.modes = {m};
  std::vector<Diagnostic> problems;
  auto a = analyzeMode(p, 0, &problems, "x.json");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].file, "x.json");
  EXPECT_NE(problems[0].message.find("group {BAT, RAD1} has no pumped component"), std::string::npos)
      << problems[0].message;
  EXPECT_THROW(analyzeModes(p), InputError);
  EXPECT_EQ(a.groups[0].drivingPump, -1);
}

TEST(ModeAnalysis, PumpPriorityDecidesBetweenTwoPumpedEnds) {
  Project p = defaultProject();
  const int m9 = p.modeIndex(9);
  auto pumpOfDtGroup = [&](const Project& q) {
    auto a = analyzeMode(q, m9, nullptr);
    return q.components[a.groups[1].drivingPump].id;  // {DT, RAD2}
  };
  EXPECT_EQ(pumpOfDtGroup(p), "RAD2");
  p.pumpPriority = {"CHL", "LCC", "DT", "RAD2"};
  EXPECT_EQ(pumpOfDtGroup(p), "DT");
  // Unlisted pumped components rank after the listed ones, in library order
  // (DT comes before RAD2 in the library).
  p.pumpPriority = {"CHL"};
  EXPECT_EQ(pumpOfDtGroup(p), "DT");
  p.pumpPriority = {"RAD2"};
  EXPECT_EQ(pumpOfDtGroup(p), "RAD2");
}

TEST(ModeAnalysis, SizeTiesAreBrokenByComponentIds) {
  const Project& p = defaultProject();
  // Mode 2: {BAT,DT} < {CAB,LCC} < {CHL,RAD1} by sorted ids, whatever the edge order.
  auto a = analyzeMode(p, p.modeIndex(2), nullptr);
  ASSERT_EQ(a.groups.size(), 3u);
  EXPECT_EQ(ids(p, a.groups[0].components), (IdSet{"BAT", "DT"}));
  EXPECT_EQ(ids(p, a.groups[1].components), (IdSet{"CAB", "LCC"}));
  EXPECT_EQ(ids(p, a.groups[2].components), (IdSet{"CHL", "RAD1"}));
}

TEST(ModeAnalysis, ModeIndexOutOfRangeThrows) {
  EXPECT_THROW(analyzeMode(defaultProject(), 13, nullptr), std::out_of_range);
  EXPECT_THROW(analyzeMode(defaultProject(), -1, nullptr), std::out_of_range);
}

}  // namespace
}  // namespace tmsarch
