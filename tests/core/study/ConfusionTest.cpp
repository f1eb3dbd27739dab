#include <gtest/gtest.h>

#include "core/study/Confusion.h"

namespace tmsarch {
namespace {

TEST(Confusion, AccuracyAndBalancedAccuracy) {
  Confusion c;
  c.add(true, true);
  c.add(false, true);
  for (int i = 0; i < 8; ++i) c.add(false, false);
  EXPECT_DOUBLE_EQ(c.accuracy(), 0.9);
  EXPECT_DOUBLE_EQ(c.balancedAccuracy(), 0.75);  // (1/2 + 8/8) / 2
  c.add(true, false);
  EXPECT_EQ(c.falsePositive, 1);
  EXPECT_DOUBLE_EQ(c.balancedAccuracy(), 0.5 * (0.5 + 8.0 / 9.0));
}

}  // namespace
}  // namespace tmsarch
