#include <gtest/gtest.h>

#include <bit>
#include <random>

#include "core/valves/HittingSet.h"

namespace tmsarch {
namespace {

using Mask = HittingSet::Mask;

TEST(HittingSet, TriangleNeedsTwoElements) {
  HittingSet hs;
  hs.add(0b011);
  hs.add(0b110);
  hs.add(0b101);
  bool found = false;
  const Mask h = hs.minimum(0, &found);
  ASSERT_TRUE(found);
  EXPECT_EQ(std::popcount(h), 2);
  EXPECT_FALSE(hs.add(0b110));  // duplicates are kept once
}

TEST(HittingSet, EmptySetCannotBeHit) {
  HittingSet hs;
  hs.add(0b1);
  hs.add(0);
  bool found = true;
  hs.minimum(0, &found);
  EXPECT_FALSE(found);
}

TEST(HittingSet, MatchesBruteForceOnRandomFamilies) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int elements = 3 + trial % 8;
    const int sets = 1 + static_cast<int>(rng() % 10);
    HittingSet hs;
    std::vector<Mask> family;
    for (int k = 0; k < sets; ++k) {
      Mask s = rng() & ((Mask{1} << elements) - 1);
      if (s == 0) s = 1;
      family.push_back(s);
      hs.add(s);
    }
    int best = elements + 1;
    for (Mask m = 0; m < (Mask{1} << elements); ++m) {
      bool hits = true;
      for (Mask s : family) hits &= (s & m) != 0;
      if (hits) best = std::min(best, std::popcount(m));
    }
    bool found = false;
    const Mask h = hs.minimum(0, &found);
    ASSERT_TRUE(found);
    for (Mask s : family) ASSERT_NE(s & h, 0u) << "trial " << trial;
    ASSERT_EQ(std::popcount(h), best) << "trial " << trial;
  }
}

}  // namespace
}  // namespace tmsarch
