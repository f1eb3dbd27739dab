#include "enumerate/PortGraph.h"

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

}  // namespace tmsarch
