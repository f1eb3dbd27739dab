#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/model/Architecture.h"
#include "core/model/Progress.h"
#include "core/model/Project.h"

namespace tmsarch {

// Contract of the enumeration stage (docs/method.md#enumeration). The implementation may add to
// these structs; it must not change the meaning of existing fields.
struct EnumerationOptions {
  int sequences = 150;
  std::uint64_t seed = 1;
  BranchPolicy policy = BranchPolicy::Random;
  bool exhaustive = false;
  std::int64_t maxStates = 1'000'000;
  double timeLimit_s = 600;
  int threads = 0;            // 0 = hardware concurrency; results never depend on it
  std::string projectFile;    // names the project in diagnostics ("" = "<project>")
  bool symmetryMemo = false;  // exhaustive: memoize up to port swaps (faster, not exact; see ExhaustiveSearch)
};
EnumerationOptions enumerationOptions(const StudySettings& settings);

struct DiscoveryPoint {
  std::int64_t explored = 0;  // sequences (sampling) or states (exhaustive)
  std::int64_t unique = 0;
};

struct EnumerationResult {
  // Unique reduced architectures, ids "arch-001"... in a deterministic order,
  // each with origin and per-mode GroupRouting::lines filled; valves are not
  // placed yet (placeValves does that).
  std::vector<Architecture> architectures;
  std::vector<DiscoveryPoint> discovery;
  // timesFound[i]: how many sampled sequences produced architectures[i]
  // (with policy `all` a sequence counts each of its architectures once);
  // 1 for every architecture of an exhaustive search, which does not sample.
  // The coverage estimate reads it (enumerate/Coverage.h).
  std::vector<std::int64_t> timesFound;
  std::int64_t sequencesExplored = 0;
  std::int64_t statesExplored = 0;
  bool completed = true;  // false when a budget or cancellation stopped the search
  double elapsed_s = 0;
};

// Throws InputError when a mode cannot be enabled (naming the mode and edge).
//
// Sampling: sequence i (0-based) shuffles the modes with a generator seeded
// from (seed, i, 0) and breaks ties between minimum augmentations with one
// seeded from (seed, i, 1); policy `random` picks uniformly over the exact
// list of minimum augmentations of each edge (every one keeps its chance),
// `first` the lexicographically smallest new-line set (lowest port ids),
// `all` branches over every one (a memoized search per sequence, bounded by
// maxStates and timeLimit_s each). Sequence results are merged in sequence
// order, so the architectures, their ids and the discovery curve are the
// same for any thread count. An architecture's origin holds the order in
// which its modes were added (enabled modes dropped early are placed where
// they were dropped), and for `random` the tie seed (seed, i, 1), so
// architectureFromSequence(origin) rebuilds it.
//
// Exhaustive: ExhaustiveSearch (memoized on the labelled port graph and the
// modes left); statesExplored counts expanded states, sequencesExplored the
// complete mode orders reached, discovery is against states. Its memo holds
// every state and final graph, about 200 bytes each.
EnumerationResult enumerateArchitectures(const Project& project, const EnumerationOptions& options,
                                         const ProgressCallback& progress = {}, const CancelFlag* cancel = nullptr);

// One sequence of mode numbers with policy `first` or `random` (ties drawn
// from tieSeed): the reduced architecture, routing filled, valves unplaced,
// canonical form set, id empty.
Architecture architectureFromSequence(const Project& project, const std::vector<int>& modeNumbers, BranchPolicy policy,
                                      std::uint64_t tieSeed = 0, const std::string& projectFile = {});

}  // namespace tmsarch
