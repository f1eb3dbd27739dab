#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/study/DecisionTree.h"

namespace tmsarch {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(DecisionTree, SplitsMidwayBetweenObservedValues) {
  const std::vector<std::vector<double>> rows = {{1}, {2}, {3}, {4}, {5}, {6}};
  const std::vector<bool> labels = {true, true, false, false, false, false};
  const DecisionTree t = DecisionTree::fit(rows, labels, {});
  ASSERT_EQ(t.nodes().size(), 3u);
  EXPECT_EQ(t.nodes()[0].feature, 0);
  EXPECT_DOUBLE_EQ(t.nodes()[0].threshold, 2.5);
  EXPECT_TRUE(t.nodes()[1].inSet);
  EXPECT_EQ(t.nodes()[1].inCount, 2);
  EXPECT_EQ(t.nodes()[1].outCount, 0);
  EXPECT_FALSE(t.nodes()[2].inSet);
  EXPECT_EQ(t.nodes()[2].outCount, 4);
  EXPECT_TRUE(t.predict({2.4}));
  EXPECT_FALSE(t.predict({2.6}));
}

// A missing value counts as larger than every observed one: the threshold
// next to it is the last observed value and NaN goes right.
TEST(DecisionTree, MissingValuesSortLast) {
  const std::vector<std::vector<double>> rows = {{kNaN}, {1}, {2}, {kNaN}};
  const std::vector<bool> labels = {false, true, true, false};
  const DecisionTree t = DecisionTree::fit(rows, labels, {});
  ASSERT_EQ(t.nodes()[0].feature, 0);
  EXPECT_DOUBLE_EQ(t.nodes()[0].threshold, 2);
  EXPECT_FALSE(t.predict({kNaN}));
  EXPECT_TRUE(t.predict({2}));
}

// The class-balanced impurity finds a rare class (4 of 50) and both tests of
// a planted two-test rule "b > 3 and a <= 1"; the purer test comes first.
TEST(DecisionTree, FindsPlantedConjunction) {
  std::vector<std::vector<double>> rows;
  std::vector<bool> labels;
  for (int rep = 0; rep < 2; ++rep)
    for (int a = 0; a < 5; ++a)
      for (int b = 0; b < 5; ++b) {
        rows.push_back({static_cast<double>(a), static_cast<double>(b)});
        labels.push_back(a <= 1 && b > 3);
      }
  const DecisionTree t = DecisionTree::fit(rows, labels, {});
  const TreeNode& root = t.nodes()[0];
  EXPECT_EQ(root.feature, 1);
  EXPECT_DOUBLE_EQ(root.threshold, 3.5);
  const TreeNode& right = t.nodes()[static_cast<std::size_t>(root.right)];
  EXPECT_EQ(right.feature, 0);
  EXPECT_DOUBLE_EQ(right.threshold, 1.5);
  const TreeNode& leaf = t.nodes()[static_cast<std::size_t>(right.left)];
  EXPECT_TRUE(leaf.inSet);
  EXPECT_EQ(leaf.inCount, 4);
  EXPECT_EQ(leaf.outCount, 0);
  EXPECT_EQ(t.featuresUsed(), std::vector<int>({0, 1}));
  Confusion c;
  for (std::size_t i = 0; i < rows.size(); ++i) c.add(t.predict(rows[i]), labels[i]);
  EXPECT_EQ(c.truePositive, 4);
  EXPECT_EQ(c.trueNegative, 46);
}

TEST(DecisionTree, DepthAndLeafSizeLimitTheTree) {
  const std::vector<std::vector<double>> rows = {{1}, {2}, {3}, {4}};
  const std::vector<bool> labels = {true, false, true, false};
  // Depth 1: one test at most.
  const DecisionTree one = DecisionTree::fit(rows, labels, {}, {1, 1});
  ASSERT_EQ(one.nodes().size(), 3u);  // the first of the equal splits, 1.5
  EXPECT_DOUBLE_EQ(one.nodes()[0].threshold, 1.5);
  EXPECT_LT(one.nodes()[1].feature, 0);
  EXPECT_LT(one.nodes()[2].feature, 0);
  // Two rows on either side at least: only 2.5 is allowed, which gains nothing.
  const DecisionTree wide = DecisionTree::fit(rows, labels, {}, {2, 2});
  EXPECT_EQ(wide.nodes().size(), 1u);
  // Fit on a subset of the rows only.
  const DecisionTree part = DecisionTree::fit(rows, labels, {0, 1}, {2, 1});
  EXPECT_EQ(part.nodes()[0].inCount + part.nodes()[0].outCount, 2);
  EXPECT_DOUBLE_EQ(part.nodes()[0].threshold, 1.5);
}

}  // namespace
}  // namespace tmsarch
