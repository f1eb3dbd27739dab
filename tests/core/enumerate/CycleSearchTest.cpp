#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <functional>
#include <map>
#include <random>
#include <set>

#include "core/enumerate/CycleSearch.h"

namespace tmsarch {
namespace {

// Shortest admissible cycle by plain enumeration of simple A.b ... A.a
// paths on existing lines only (an independent, slow reference).
int referenceShortest(const PortGraph& g, const CycleQuery& q) {
  int best = -1;
  const int start = PortGraph::portB(q.a), end = PortGraph::portA(q.a);
  std::function<void(int, std::uint64_t, bool, int)> walk = [&](int u, std::uint64_t seen, bool passedB, int len) {
    std::vector<std::pair<int, int>> moves;  // (next, cost)
    const int c = PortGraph::componentOf(u);
    if (c == q.b || ((q.passThrough >> c) & 1)) moves.push_back({PortGraph::partner(u), 2});
    for (int v = 0; v < g.junctions(); ++v)
      if (g.hasLine(u, v)) moves.push_back({v, 1});
    for (auto [v, cost] : moves) {
      if (!((q.junctions >> v) & 1) || ((seen >> v) & 1)) continue;
      const bool pb = passedB || (cost == 2 && c == q.b);
      if (v == end) {
        if (cost == 1 && pb && (best < 0 || len + 1 + 2 < best)) best = len + 1 + 2;
        continue;
      }
      walk(v, seen | (std::uint64_t{1} << v), pb, len + cost);
    }
  };
  if (((q.junctions >> start) & 1) && ((q.junctions >> end) & 1)) walk(start, std::uint64_t{1} << start, false, 0);
  return best;
}

TEST(CycleSearch, EmptyGraphNeedsTwoDirectLines) {
  PortGraph g(3);
  CycleQuery q{0, 1, 0b111111, 0};
  auto c = cheapestCycle(g, q);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->newLines.size(), 2u);
  EXPECT_EQ(c->length, 6);  // two lines and the links of A and B
  auto all = minimumAugmentations(g, q, 2);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].newLines, (std::vector<int>{lineCode(0, 2), lineCode(1, 3)}));
  EXPECT_EQ(all[1].newLines, (std::vector<int>{lineCode(0, 3), lineCode(1, 2)}));
}

TEST(CycleSearch, ExistingCycleIsFoundWithoutNewLines) {
  PortGraph g(3);
  g.addLine(1, 4);  // A.b - C.a
  g.addLine(5, 2);  // C.b - B.a
  g.addLine(3, 0);  // B.b - A.a
  CycleQuery q{0, 1, 0b111111, 0};
  auto blocked = cheapestCycle(g, q);
  ASSERT_TRUE(blocked);
  EXPECT_EQ(blocked->newLines.size(), 1u);  // C may not be passed: one new line A.b - B.a
  q.passThrough = 1u << 2;
  auto c = cheapestCycle(g, q);
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->newLines.empty());
  EXPECT_EQ(c->length, 3 + 6);
  EXPECT_EQ(c->components, 0b111u);
}

// docs/method.md#policies: the exact list equals trying every set of c candidate lines, and
// c is the least size with any success; on random states of 5 components.
TEST(CycleSearch, AugmentationsEqualBruteForceOverCandidateSets) {
  std::mt19937_64 rng(7);
  int checked = 0, withTwo = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 5;
    PortGraph g(n);
    for (int k = 0; k < 6; ++k) {
      int u = static_cast<int>(rng() % 10), v = static_cast<int>(rng() % 10);
      if (g.canAdd(u, v)) g.addLine(u, v);
    }
    CycleQuery q;
    q.a = static_cast<int>(rng() % n);
    do q.b = static_cast<int>(rng() % n);
    while (q.b == q.a);
    q.junctions = (3ull << (2 * q.a)) | (3ull << (2 * q.b));
    for (int j = 0; j < 10; ++j)
      if (rng() % 3) q.junctions |= 1ull << j;
    for (int c = 0; c < n; ++c)
      if (c != q.a && c != q.b && rng() % 2) q.passThrough |= 1ull << c;

    auto cheapest = cheapestCycle(g, q);
    ASSERT_TRUE(cheapest);
    const int count = static_cast<int>(cheapest->newLines.size());
    std::vector<std::pair<int, int>> candidates;
    for (int u = 0; u < 10; ++u)
      for (int v = u + 1; v < 10; ++v)
        if (((q.junctions >> u) & 1) && ((q.junctions >> v) & 1) && g.canAdd(u, v)) candidates.push_back({u, v});
    // Brute force: every set of size k < count fails; the sets of size count that work.
    std::map<std::vector<int>, int> expected;
    std::function<void(std::size_t, PortGraph&, std::vector<int>&, int)> choose = [&](std::size_t from, PortGraph& h,
                                                                                      std::vector<int>& set, int k) {
      if (static_cast<int>(set.size()) == k) {
        int len = referenceShortest(h, q);
        if (len >= 0) expected[set] = len;
        return;
      }
      for (std::size_t i = from; i < candidates.size(); ++i) {
        PortGraph next = h;
        next.addLine(candidates[i].first, candidates[i].second);
        set.push_back(lineCode(candidates[i].first, candidates[i].second));
        choose(i + 1, next, set, k);
        set.pop_back();
      }
    };
    for (int k = 0; k < count; ++k) {
      PortGraph h = g;
      std::vector<int> set;
      expected.clear();
      choose(0, h, set, k);
      EXPECT_TRUE(expected.empty()) << "a smaller augmentation of size " << k << " exists";
    }
    PortGraph h = g;
    std::vector<int> set;
    expected.clear();
    choose(0, h, set, count);
    auto list = count == 0 ? std::vector<PortCycle>{*cheapest} : minimumAugmentations(g, q, count);
    std::map<std::vector<int>, int> got;
    for (const auto& c : list) got[c.newLines] = c.length;
    if (count == 0) {
      EXPECT_EQ(cheapest->length, referenceShortest(g, q));
    } else {
      EXPECT_EQ(got, expected) << "trial " << trial;
      // The flow's cheapest cycle is one of the shortest over all minimum augmentations.
      int shortest = 1 << 30;
      for (auto& [s, len] : expected) shortest = std::min(shortest, len);
      EXPECT_EQ(cheapest->length, shortest);
    }
    // Every listed cycle is admissible and uses exactly its new lines.
    for (const auto& c : list) {
      for (int j : c.junctions) EXPECT_TRUE((q.junctions >> j) & 1);
      EXPECT_TRUE((c.components >> q.a) & 1);
      EXPECT_TRUE((c.components >> q.b) & 1);
      EXPECT_EQ(c.components & ~(q.passThrough | (1ull << q.a) | (1ull << q.b)), 0u);
      EXPECT_EQ(static_cast<int>(c.newLines.size()), count);
    }
    ++checked;
    withTwo += count == 2;
  }
  EXPECT_EQ(checked, 60);
  EXPECT_GT(withTwo, 5);
}

}  // namespace
}  // namespace tmsarch
