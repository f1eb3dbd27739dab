#pragma once

#include <cstdint>
#include <vector>

namespace tmsarch {

// Exact minimum hitting set over at most 64 elements: the smallest set of
// elements (bits) that intersects every given set. Iterative deepening on the
// size with a branch and bound below it: branch on the unhit set with the
// fewest elements (the j-th child takes its j-th element and forbids the ones
// before it, so no solution is visited twice); cut when a greedy packing of
// pairwise disjoint unhit sets needs more elements than the budget left.
class HittingSet {
 public:
  using Mask = std::uint64_t;

  // Adds a set; returns false when it was already there. An empty set cannot
  // be hit: minimum() then has no answer.
  bool add(Mask set);
  std::size_t size() const { return sets_.size(); }

  // A minimum hitting set, searched from size `atLeast` upwards (a known
  // lower bound). Returns the elements as a mask; *found = false when some set
  // is empty.
  Mask minimum(int atLeast, bool* found);
  std::int64_t nodesVisited() const { return nodes_; }

 private:
  bool search(Mask chosen, Mask forbidden, int budget, Mask* answer);

  std::vector<Mask> sets_;
  std::int64_t nodes_ = 0;
};

}  // namespace tmsarch
