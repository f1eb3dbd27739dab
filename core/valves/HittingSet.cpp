#include "core/valves/HittingSet.h"

#include <algorithm>
#include <bit>

namespace tmsarch {

bool HittingSet::add(Mask set) {
  if (std::find(sets_.begin(), sets_.end(), set) != sets_.end()) return false;
  sets_.push_back(set);
  return true;
}

HittingSet::Mask HittingSet::minimum(int atLeast, bool* found) {
  *found = std::none_of(sets_.begin(), sets_.end(), [](Mask s) { return s == 0; });
  if (!*found) return 0;
  // Sorting by size makes the greedy packing take small sets first.
  std::stable_sort(sets_.begin(), sets_.end(), [](Mask x, Mask y) { return std::popcount(x) < std::popcount(y); });
  Mask answer = 0;
  for (int k = std::max(atLeast, 0);; ++k)
    if (search(0, 0, k, &answer)) return answer;
}

bool HittingSet::search(Mask chosen, Mask forbidden, int budget, Mask* answer) {
  ++nodes_;
  // Unhit sets, restricted to the elements still allowed; sorted by size already.
  Mask packed = 0;
  int packing = 0;
  Mask branch = 0;
  int branchSize = 65;
  for (Mask s : sets_) {
    if (s & chosen) continue;
    const Mask open = s & ~forbidden;
    if (open == 0) return false;
    const int size = std::popcount(open);
    if (size < branchSize) {
      branchSize = size;
      branch = open;
    }
    if ((open & packed) == 0) {
      packed |= open;
      ++packing;
    }
  }
  if (branch == 0) {
    *answer = chosen;
    return true;
  }
  if (packing > budget) return false;
  for (Mask rest = branch; rest; rest &= rest - 1) {
    const Mask element = rest & (~rest + 1);
    if (search(chosen | element, forbidden, budget - 1, answer)) return true;
    forbidden |= element;
  }
  return false;
}

}  // namespace tmsarch
