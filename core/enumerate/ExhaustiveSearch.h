#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <unordered_set>
#include <vector>

#include "core/enumerate/SequenceRunner.h"
#include "core/model/Progress.h"
#include "core/model/StudySettings.h"

namespace tmsarch {

// Depth-first search over mode orders and, with policy `all`, over all
// minimum augmentations (docs/method.md#enumeration). A state is the port graph plus the modes
// still to add (those it already enables are dropped on arrival). States are
// memoized on the exact (labelled) graph: the greedy routing breaks ties by
// junction ids, so two isomorphic graphs may route later modes differently,
// and only the labelled state makes the search equal to trying every order.
class ExhaustiveSearch {
 public:
  struct Limits {
    std::int64_t maxStates = 1'000'000;
    double timeLimit_s = 600;
    const CancelFlag* cancel = nullptr;
    // Memoize on the port-swap-normalized graph instead: up to 2^n times
    // fewer states, but no longer exact, since ties broken by port ids may
    // route a relabelled state differently (an option for reach, off by default).
    bool symmetryMemo = false;
  };
  // Called for every complete architecture state (all modes added), with the
  // states expanded so far. Leaves repeat when different paths reach the same
  // final graph; deduplication is the caller's.
  using LeafFn = std::function<void(const SequenceRun& leaf, std::int64_t states)>;

  ExhaustiveSearch(const EnumerationContext& ctx, BranchPolicy policy, std::uint64_t seed, Limits limits);

  // Free mode order when `sequence` is empty; otherwise modes are added in
  // the given order of mode indices (policy `all` on one sampled sequence).
  void run(const std::vector<int>& modeIndices, const std::vector<int>& sequence, const LeafFn& onLeaf);

  std::int64_t states() const { return states_; }
  bool completed() const { return completed_; }

 private:
  struct StateKey {
    PortGraph graph;
    std::uint64_t remaining;
    bool operator==(const StateKey&) const = default;
  };
  struct StateKeyHash {
    std::size_t operator()(const StateKey& k) const { return k.graph.hash() ^ (k.remaining * 0x9e3779b97f4a7c15ull); }
  };

  void expand(SequenceRun& run, std::vector<int>& remaining);
  bool outOfBudget();
  std::vector<ModeRouter::Outcome> outcomes(int mode, const PortGraph& graph) const;

  const EnumerationContext& ctx_;
  BranchPolicy policy_;
  std::uint64_t seed_;
  Limits limits_;
  std::vector<int> sequence_;
  const LeafFn* onLeaf_ = nullptr;
  std::unordered_set<StateKey, StateKeyHash> seen_;
  std::int64_t states_ = 0;
  bool completed_ = true;
  bool stopped_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace tmsarch
