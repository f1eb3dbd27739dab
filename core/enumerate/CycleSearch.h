#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/enumerate/PortGraph.h"

namespace tmsarch {

// What a cycle serving one heat transfer (A, B) may use (docs/method.md#enumeration): the
// junctions that are unreserved or reserved by the edge's group, and the
// components of allowed_i(A, B) other than A and B that it may pass through.
struct CycleQuery {
  int a = -1;
  int b = -1;
  std::uint64_t junctions = 0;    // admissible junctions (bit j)
  std::uint64_t passThrough = 0;  // components (bit c) the cycle may pass, A and B excluded
};

// A simple cycle through A and B in the port graph, as the junction
// sequence A.x ... B.y B.y' ... A.x' (a component between two consecutive
// ports of the same component in the sequence is passed through).
struct PortCycle {
  std::vector<int> junctions;    // in cycle order, starting at a port of A
  std::vector<int> lines;        // sorted line codes of every line on the cycle
  std::vector<int> newLines;     // sorted line codes of lines not yet in the graph
  std::uint64_t components = 0;  // components passed, A and B included
  int length = 0;                // lines + 2 component links per component passed
  bool operator==(const PortCycle&) const = default;
};

// The cycle with the fewest new lines and, among those, the shortest: a
// min-cost flow of two units from A's ports to B's ports with unit junction
// capacities (node splitting, Suurballe), where existing lines cost 1,
// passing a component costs its 2 links and a candidate new line costs a
// constant larger than any all-existing cycle. Successive shortest paths with
// Bellman-Ford on a few dozen nodes: cheaper than a general library call and
// free of allocations beyond one workspace. nullopt when no cycle exists
// even with new lines (A and B have no admissible ports).
std::optional<PortCycle> cheapestCycle(const PortGraph& graph, const CycleQuery& query);

// Every set of exactly `count` new lines (count = the minimum, as found by
// cheapestCycle) whose addition makes an admissible cycle exist, each with
// the shortest cycle it creates; sorted by their new-line codes. A depth-first
// walk over simple cycles starting at A.b and closing at A.a that may take
// at most `count` non-existing lines; every admissible cycle after a minimum
// augmentation uses all its new lines, so each set appears with all its
// cycles, and each undirected cycle is walked once.
std::vector<PortCycle> minimumAugmentations(const PortGraph& graph, const CycleQuery& query, int count);

}  // namespace tmsarch
