#include <gtest/gtest.h>

#include <random>

#include "core/study/Pareto.h"

namespace tmsarch {
namespace {

std::vector<ObjectivePoint> pts(std::vector<std::pair<double, double>> xy) {
  std::vector<ObjectivePoint> out;
  for (auto [x, y] : xy) out.push_back({x, y});
  return out;
}

TEST(Pareto, SinglePointIsTheFront) {
  EXPECT_EQ(paretoFront(pts({{3, 7}})), std::vector<bool>({true}));
  EXPECT_EQ(paretoRanks(pts({{3, 7}})), std::vector<int>({0}));
}

TEST(Pareto, EmptyInputGivesEmptyFront) {
  EXPECT_TRUE(paretoFront({}).empty());
}

TEST(Pareto, DuplicatePointsAreBothOnTheFront) {
  // (2,2) twice: neither dominates the other; (3,3) is dominated by both.
  EXPECT_EQ(paretoFront(pts({{2, 2}, {3, 3}, {2, 2}})), std::vector<bool>({true, false, true}));
}

TEST(Pareto, TieInOneObjectiveKeepsOnlyTheBetterOther) {
  // Equal x: the smaller y dominates. Equal y: the smaller x dominates.
  EXPECT_EQ(paretoFront(pts({{5, 1.0}, {5, 0.5}, {4, 2.0}, {6, 2.0}})), std::vector<bool>({false, true, true, false}));
}

TEST(Pareto, AllDominatedButOne) {
  EXPECT_EQ(paretoFront(pts({{3, 3}, {1, 1}, {2, 5}, {4, 1}, {1, 2}})),
            std::vector<bool>({false, true, false, false, false}));
}

TEST(Pareto, StaircaseAllOnTheFront) {
  EXPECT_EQ(paretoFront(pts({{1, 4}, {2, 3}, {3, 2}, {4, 1}})), std::vector<bool>(4, true));
}

TEST(Pareto, RanksPeelFrontsInOrder) {
  // Front 0: (1,3) (3,1); front 1: (2,4) (4,2); front 2: (5,5).
  EXPECT_EQ(paretoRanks(pts({{5, 5}, {1, 3}, {2, 4}, {3, 1}, {4, 2}})), std::vector<int>({2, 0, 1, 0, 1}));
}

TEST(Pareto, UnsetOrNonFinitePointsTakeNoPart) {
  std::vector<ObjectivePoint> p = {
      {1.0, std::nullopt}, {2.0, 2.0}, {std::nullopt, 0.0}, {0.0, std::numeric_limits<double>::quiet_NaN()}};
  EXPECT_EQ(paretoRanks(p), std::vector<int>({-1, 0, -1, -1}));
}

bool bruteDominated(const std::vector<ObjectivePoint>& p, std::size_t q, const std::vector<bool>& alive) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (alive[i] && i != q && dominates(*p[i].x, *p[i].y, *p[q].x, *p[q].y)) return true;
  return false;
}

TEST(Pareto, MatchesBruteForceOnRandomPointsWithManyTies) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 40);
    const int range = 1 + static_cast<int>(rng() % 8);  // small ranges force ties and duplicates
    std::vector<ObjectivePoint> p;
    for (int i = 0; i < n; ++i) p.push_back({double(rng() % range), double(rng() % range) * 0.5});
    // Brute force: peel fronts by the O(n^2) definition.
    std::vector<int> expected(n, -1);
    std::vector<bool> alive(n, true);
    for (int rank = 0, left = n; left > 0; ++rank) {
      std::vector<int> front;
      for (int q = 0; q < n; ++q)
        if (alive[q] && !bruteDominated(p, q, alive)) front.push_back(q);
      ASSERT_FALSE(front.empty());
      for (int q : front) expected[q] = rank, alive[q] = false, --left;
    }
    ASSERT_EQ(paretoRanks(p), expected) << "trial " << trial;
    std::vector<bool> front = paretoFront(p);
    for (int q = 0; q < n; ++q) ASSERT_EQ(front[q], expected[q] == 0);
  }
}

}  // namespace
}  // namespace tmsarch
