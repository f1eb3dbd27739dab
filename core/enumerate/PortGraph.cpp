#include "core/enumerate/PortGraph.h"

#include <bit>

namespace tmsarch {

int PortGraph::lineCount() const {
  int twice = 0;
  for (auto row : adj_) twice += std::popcount(row);
  return twice / 2;
}

std::size_t PortGraph::hash() const {
  std::uint64_t h = 0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(components_);
  for (auto row : adj_) {
    h ^= row + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdull;
  }
  return static_cast<std::size_t>(h ^ (h >> 33));
}

PortGraph portSwapNormalized(const PortGraph& graph) {
  const int n = graph.components();
  if (n > kMaxSwapComponents) return graph;
  PortGraph best = graph, candidate = graph;
  std::vector<std::uint64_t> rows(graph.rows());
  for (std::uint32_t swaps = 1; swaps < (1u << n); ++swaps) {
    std::uint64_t even = 0;  // bit 2c set for every swapped component c
    for (int c = 0; c < n; ++c)
      if ((swaps >> c) & 1) even |= std::uint64_t{1} << (2 * c);
    const std::uint64_t pairs = even | (even << 1);
    std::vector<std::uint64_t> swapped(rows.size());
    for (int j = 0; j < 2 * n; ++j) {
      const std::uint64_t r = rows[j];
      const std::uint64_t moved = (r & ~pairs) | ((r & even) << 1) | ((r >> 1) & even);
      const int to = ((swaps >> (j >> 1)) & 1) ? (j ^ 1) : j;
      swapped[to] = moved;
    }
    if (swapped < best.rows()) best = PortGraph::fromRows(n, std::move(swapped));
  }
  return best;
}

}  // namespace tmsarch
