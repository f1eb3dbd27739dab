#include "core/study/ScreeningFunnel.h"

#include <algorithm>
#include <numeric>

namespace tmsarch {

ScreeningChoice chooseForFullSuite(const std::vector<ObjectivePoint>& points, const std::vector<std::string>& ids,
                                   int keep) {
  const std::size_t n = points.size();
  ScreeningChoice choice;
  choice.full.assign(n, false);
  choice.rank.assign(n, 0);
  choice.reason.assign(n, "");
  std::vector<int> zeroBased = paretoRanks(points);
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < n; ++i) {
    if (zeroBased[i] < 0) continue;
    choice.rank[i] = zeroBased[i] + 1;
    choice.ranks = std::max(choice.ranks, choice.rank[i]);
    order.push_back(i);
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (choice.rank[a] != choice.rank[b]) return choice.rank[a] < choice.rank[b];
    if (ids[a] != ids[b]) return ids[a] < ids[b];
    return a < b;
  });
  const std::string kept = "the " + std::to_string(keep) + " kept";
  std::size_t taken = 0;
  for (std::size_t i : order) {
    const std::string where = "rank " + std::to_string(choice.rank[i]) + " of " + std::to_string(choice.ranks);
    if (taken < static_cast<std::size_t>(keep)) {
      choice.full[i] = true;
      choice.reason[i] = where + ", within " + kept;
      ++taken;
    } else if (choice.rank[i] == 1) {
      choice.full[i] = true;
      choice.reason[i] = where + ", beyond " + kept + " but on the screening front";
    } else {
      choice.reason[i] = where + ", beyond " + kept;
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (choice.rank[i] == 0) choice.reason[i] = "no screening objective (an objective scenario failed)";
  return choice;
}

ScreeningCounts screeningCounts(const StudyResult& study) {
  ScreeningCounts counts;
  for (const ArchitectureResult& r : study.architectures) {
    counts.screened += r.stage != StudyStage::NotSimulated;
    counts.full += r.stage == StudyStage::Full;
  }
  return counts;
}

}  // namespace tmsarch
