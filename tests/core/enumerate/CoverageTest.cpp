#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/enumerate/Coverage.h"

namespace tmsarch {
namespace {

// Six architectures found 1, 1, 1, 2, 2 and 3 times in 10 sequences:
// f1 = 3, f2 = 2, S = 6 + 9/4 = 8.25; r = 3/2, var = 2 (9/8 + 27/8 + 81/64)
// = 11.53125; T = 2.25, K = exp(1.96 sqrt(ln(1 + 11.53125/5.0625))).
TEST(Chao1, ClassicFormWithDoubletons) {
  const CoverageEstimate e = chao1Estimate({1, 1, 1, 2, 2, 3}, 10);
  EXPECT_EQ(e.samples, 10);
  EXPECT_EQ(e.observed, 6);
  EXPECT_EQ(e.singletons, 3);
  EXPECT_EQ(e.doubletons, 2);
  EXPECT_FALSE(e.biasCorrected);
  EXPECT_DOUBLE_EQ(e.chao1, 8.25);
  EXPECT_DOUBLE_EQ(e.variance, 11.53125);
  const double k = std::exp(1.96 * std::sqrt(std::log(59.0 / 18.0)));  // 1 + 41/18
  EXPECT_NEAR(e.lower95, 6 + 2.25 / k, 1e-12);
  EXPECT_NEAR(e.upper95, 6 + 2.25 * k, 1e-12);
  EXPECT_NEAR(e.lower95, 6.2659014, 1e-6);
  EXPECT_NEAR(e.upper95, 25.0390099, 1e-6);
  EXPECT_DOUBLE_EQ(e.observedShare, 6 / 8.25);
}

// Four architectures found 1, 1, 1, 3 times: f2 = 0, so the bias-corrected
// form S = 4 + 3*2/2 = 7; var = 3 + 3*25/4 - 81/28 = 18.857142857...
TEST(Chao1, BiasCorrectedFormWithoutDoubletons) {
  const CoverageEstimate e = chao1Estimate({1, 1, 1, 3}, 6);
  EXPECT_TRUE(e.biasCorrected);
  EXPECT_EQ(e.singletons, 3);
  EXPECT_EQ(e.doubletons, 0);
  EXPECT_DOUBLE_EQ(e.chao1, 7.0);
  EXPECT_NEAR(e.variance, 3 + 18.75 - 81.0 / 28, 1e-12);
  const double k = std::exp(1.96 * std::sqrt(std::log(1 + e.variance / 9)));
  EXPECT_NEAR(e.lower95, 4 + 3 / k, 1e-12);
  EXPECT_NEAR(e.upper95, 4 + 3 * k, 1e-12);
  EXPECT_NEAR(e.lower95, 4.3735245, 1e-6);
  EXPECT_NEAR(e.upper95, 28.0948049, 1e-6);
}

// One singleton and no doubleton: f1 (f1 - 1) / 2 = 0 unseen; the interval
// collapses onto S_obs.
TEST(Chao1, NothingUnseenGivesTheObservedCount) {
  const CoverageEstimate e = chao1Estimate({1, 4}, 5);
  EXPECT_DOUBLE_EQ(e.chao1, 2.0);
  EXPECT_DOUBLE_EQ(e.lower95, 2.0);
  EXPECT_DOUBLE_EQ(e.upper95, 2.0);
  EXPECT_DOUBLE_EQ(e.observedShare, 1.0);
  const CoverageEstimate none = chao1Estimate({}, 0);
  EXPECT_EQ(none.observed, 0);
  EXPECT_DOUBLE_EQ(none.chao1, 0.0);
  EXPECT_DOUBLE_EQ(none.observedShare, 0.0);
}

TEST(Chao1, RefusesACountBelowOne) {
  EXPECT_THROW(chao1Estimate({1, 0}, 2), std::invalid_argument);
}

TEST(ComplexityDistribution, CountsPerFactorInIncreasingOrder) {
  const auto d = complexityDistribution({7, 5, 7, 9, 5, 7});
  ASSERT_EQ(d.size(), 3u);
  auto it = d.begin();
  EXPECT_EQ(it->first, 5);
  EXPECT_EQ(it->second, 2);
  ++it;
  EXPECT_EQ(it->first, 7);
  EXPECT_EQ(it->second, 3);
  ++it;
  EXPECT_EQ(it->first, 9);
  EXPECT_EQ(it->second, 1);
}

}  // namespace
}  // namespace tmsarch

#include <numeric>

#include "core/enumerate/Enumerator.h"
#include "core/model/ProjectFile.h"

namespace tmsarch {
namespace {

// With policy `random` each sequence yields one architecture: the counts add
// up to the sequences, the first finder of each counts, and the counts do
// not depend on the thread count (they are merged in sequence order).
TEST(TimesFound, EverySequenceCountsOnceAndThreadsDoNotMatter) {
  EnumerationOptions o;
  o.sequences = 300;
  o.seed = 7;
  o.threads = 1;
  const EnumerationResult one = enumerateArchitectures(defaultProject(), o);
  o.threads = 2;
  const EnumerationResult two = enumerateArchitectures(defaultProject(), o);
  ASSERT_EQ(one.timesFound.size(), one.architectures.size());
  EXPECT_EQ(std::accumulate(one.timesFound.begin(), one.timesFound.end(), std::int64_t{0}), 300);
  EXPECT_EQ(one.timesFound, two.timesFound);
  for (std::int64_t count : one.timesFound) EXPECT_GE(count, 1);
  // The discovery curve ends at the number of distinct architectures.
  EXPECT_EQ(one.discovery.back().unique, static_cast<std::int64_t>(one.timesFound.size()));
}

}  // namespace
}  // namespace tmsarch
