#include "core/study/DecisionTree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tmsarch {

namespace {

constexpr double kMinGain = 1e-9;

struct Weights {
  double in = 1;
  double out = 1;
};

// Gini impurity of a node holding weighted mass `in` and `out`.
double gini(double in, double out) {
  const double total = in + out;
  if (total <= 0) return 0;
  const double p = in / total;
  return 2 * p * (1 - p);
}

// A missing value sorts after every observed one.
double sortKey(double x) {
  return std::isnan(x) ? std::numeric_limits<double>::infinity() : x;
}

struct Split {
  int feature = -1;
  double threshold = 0;
  double gain = 0;
};

class Grower {
 public:
  Grower(const std::vector<std::vector<double>>& rows, const std::vector<bool>& labels, const TreeOptions& options,
         Weights w, std::vector<TreeNode>& nodes)
      : rows_(rows), labels_(labels), options_(options), w_(w), nodes_(nodes) {}

  int grow(const std::vector<int>& samples, int depth) {
    TreeNode node;
    for (int s : samples) (labels_[static_cast<std::size_t>(s)] ? node.inCount : node.outCount)++;
    node.inSet = node.inCount * w_.in > node.outCount * w_.out;
    const int index = static_cast<int>(nodes_.size());
    nodes_.push_back(node);
    if (depth >= options_.maxDepth || node.inCount == 0 || node.outCount == 0) return index;
    const Split best = bestSplit(samples, node);
    if (best.feature < 0) return index;
    std::vector<int> left, right;
    for (int s : samples)
      (rows_[static_cast<std::size_t>(s)][static_cast<std::size_t>(best.feature)] <= best.threshold ? left : right)
          .push_back(s);
    const int l = grow(left, depth + 1);
    const int r = grow(right, depth + 1);
    nodes_[static_cast<std::size_t>(index)].feature = best.feature;
    nodes_[static_cast<std::size_t>(index)].threshold = best.threshold;
    nodes_[static_cast<std::size_t>(index)].left = l;
    nodes_[static_cast<std::size_t>(index)].right = r;
    return index;
  }

 private:
  Split bestSplit(const std::vector<int>& samples, const TreeNode& node) const {
    const double totalIn = node.inCount * w_.in, totalOut = node.outCount * w_.out;
    const double parent = gini(totalIn, totalOut);
    const double mass = totalIn + totalOut;
    Split best;
    const std::size_t features = rows_.empty() ? 0 : rows_.front().size();
    std::vector<std::pair<double, bool>> column(samples.size());
    for (std::size_t f = 0; f < features; ++f) {
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const auto s = static_cast<std::size_t>(samples[i]);
        column[i] = {sortKey(rows_[s][f]), labels_[s]};
      }
      std::sort(column.begin(), column.end());
      double leftIn = 0, leftOut = 0;
      for (std::size_t i = 0; i + 1 < column.size(); ++i) {
        (column[i].second ? leftIn : leftOut) += column[i].second ? w_.in : w_.out;
        const double here = column[i].first, next = column[i + 1].first;
        if (here == next || std::isinf(here)) continue;
        const auto leftCount = static_cast<int>(i + 1);
        if (leftCount < options_.minLeaf || static_cast<int>(column.size()) - leftCount < options_.minLeaf) continue;
        const double leftMass = leftIn + leftOut, rightMass = mass - leftMass;
        const double children =
            (leftMass * gini(leftIn, leftOut) + rightMass * gini(totalIn - leftIn, totalOut - leftOut)) / mass;
        const double gain = parent - children;
        if (gain > best.gain + kMinGain) {
          // Midway between observed values; next to a missing value, the last observed one.
          best = {static_cast<int>(f), std::isinf(next) ? here : 0.5 * (here + next), gain};
        }
      }
    }
    return best;
  }

  const std::vector<std::vector<double>>& rows_;
  const std::vector<bool>& labels_;
  const TreeOptions& options_;
  Weights w_;
  std::vector<TreeNode>& nodes_;
};

}  // namespace

DecisionTree DecisionTree::fit(const std::vector<std::vector<double>>& rows, const std::vector<bool>& labels,
                               const std::vector<int>& samples, const TreeOptions& options) {
  std::vector<int> all = samples;
  if (all.empty()) {
    all.resize(rows.size());
    std::iota(all.begin(), all.end(), 0);
  }
  int in = 0;
  for (int s : all) in += labels[static_cast<std::size_t>(s)] ? 1 : 0;
  const int out = static_cast<int>(all.size()) - in;
  // Class-balanced weights: each class carries half the mass.
  Weights w;
  if (in > 0 && out > 0) w = {0.5 * static_cast<double>(all.size()) / in, 0.5 * static_cast<double>(all.size()) / out};
  DecisionTree tree;
  Grower(rows, labels, options, w, tree.nodes_).grow(all, 0);
  return tree;
}

bool DecisionTree::predict(const std::vector<double>& row) const {
  int n = 0;
  while (nodes_[static_cast<std::size_t>(n)].feature >= 0) {
    const TreeNode& node = nodes_[static_cast<std::size_t>(n)];
    n = row[static_cast<std::size_t>(node.feature)] <= node.threshold ? node.left : node.right;
  }
  return nodes_[static_cast<std::size_t>(n)].inSet;
}

std::vector<int> DecisionTree::featuresUsed() const {
  std::vector<int> used;
  for (const TreeNode& n : nodes_)
    if (n.feature >= 0) used.push_back(n.feature);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  return used;
}

}  // namespace tmsarch
