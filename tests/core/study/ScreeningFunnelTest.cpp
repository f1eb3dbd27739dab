#include "core/study/ScreeningFunnel.h"

#include <gtest/gtest.h>

namespace tmsarch {
namespace {

// Eight points worked by hand (x = complexity factor, y = objective):
//   a(1,5) b(2,3) c(3,1)  the staircase no point dominates: rank 1
//   x(2,5) m(3,4) k(3,4)  x is beaten by a and b, m and k by b; among what
//                         is left nothing beats them (m and k are equal and
//                         do not dominate each other): rank 2
//   f(4,6)                beaten by m (and k) even then: rank 3
//   h(-)                  no objective: takes no part
const std::vector<ObjectivePoint> kPoints = {{1.0, 5.0}, {2.0, 3.0}, {3.0, 1.0}, {2.0, 5.0},
                                             {3.0, 4.0}, {3.0, 4.0}, {4.0, 6.0}, {}};
const std::vector<std::string> kIds = {"a", "b", "c", "x", "m", "k", "f", "h"};

TEST(ScreeningFunnel, NonDominatedRanksOfAHandWorkedSet) {
  EXPECT_EQ(paretoRanks(kPoints), (std::vector<int>{0, 0, 0, 1, 1, 1, 2, -1}));
  const ScreeningChoice choice = chooseForFullSuite(kPoints, kIds, 4);
  EXPECT_EQ(choice.rank, (std::vector<int>{1, 1, 1, 2, 2, 2, 3, 0}));
  EXPECT_EQ(choice.ranks, 3);
}

TEST(ScreeningFunnel, WholeRanksFirstThenIdsWithinTheCrossingRank) {
  // Keep 4: the three of rank 1, then of rank 2 (k, m, x by id) only k.
  const ScreeningChoice choice = chooseForFullSuite(kPoints, kIds, 4);
  EXPECT_EQ(choice.full, (std::vector<bool>{true, true, true, false, false, true, false, false}));
  EXPECT_EQ(choice.reason[0], "rank 1 of 3, within the 4 kept");
  EXPECT_EQ(choice.reason[5], "rank 2 of 3, within the 4 kept");
  EXPECT_EQ(choice.reason[4], "rank 2 of 3, beyond the 4 kept");
  EXPECT_EQ(choice.reason[3], "rank 2 of 3, beyond the 4 kept");
  EXPECT_EQ(choice.reason[6], "rank 3 of 3, beyond the 4 kept");
  EXPECT_EQ(choice.reason[7], "no screening objective (an objective scenario failed)");
}

TEST(ScreeningFunnel, TheScreeningFrontGoesOnEvenBeyondTheCut) {
  const ScreeningChoice choice = chooseForFullSuite(kPoints, kIds, 2);
  EXPECT_EQ(choice.full, (std::vector<bool>{true, true, true, false, false, false, false, false}));
  EXPECT_EQ(choice.reason[1], "rank 1 of 3, within the 2 kept");
  EXPECT_EQ(choice.reason[2], "rank 1 of 3, beyond the 2 kept but on the screening front");
}

TEST(ScreeningFunnel, KeepingMoreThanThereAreTakesEveryRankedPoint) {
  const ScreeningChoice choice = chooseForFullSuite(kPoints, kIds, 100);
  EXPECT_EQ(choice.full, (std::vector<bool>{true, true, true, true, true, true, true, false}));
  EXPECT_EQ(choice.reason[6], "rank 3 of 3, within the 100 kept");
}

}  // namespace
}  // namespace tmsarch
