#pragma once

#include <vector>

#include "core/study/Confusion.h"

namespace tmsarch {

// A shallow classification tree (CART with class-balanced Gini impurity,
// docs/method.md#explaining-the-front): is a row in the set or not. Each
// inner node tests x[feature] <= threshold; a missing value (NaN) fails the
// test, so it counts as larger than every observed value.
struct TreeNode {
  int feature = -1;  // -1: a leaf
  double threshold = 0;
  int left = -1;  // node index when the test holds
  int right = -1;
  bool inSet = false;  // a leaf's prediction: its class-balanced majority
  int inCount = 0;     // training rows in the set that reach the node
  int outCount = 0;
};

struct TreeOptions {
  int maxDepth = 2;  // 2 tests at most on any path: readable as one rule
  int minLeaf = 2;   // fewest training rows on either side of a split
};

class DecisionTree {
 public:
  // Grows a tree on the rows `samples` of `rows` (all rows when empty). Ties
  // between splits go to the lower feature index, then the lower threshold,
  // so the tree depends on the data only.
  static DecisionTree fit(const std::vector<std::vector<double>>& rows, const std::vector<bool>& labels,
                          const std::vector<int>& samples, const TreeOptions& options = {});

  bool predict(const std::vector<double>& row) const;
  const std::vector<TreeNode>& nodes() const { return nodes_; }  // nodes()[0] is the root
  std::vector<int> featuresUsed() const;                         // sorted, distinct

 private:
  std::vector<TreeNode> nodes_;
};

}  // namespace tmsarch
