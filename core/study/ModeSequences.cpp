#include "core/study/ModeSequences.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "core/study/TextJoin.h"

namespace tmsarch {

std::vector<SequenceCount> modeSequenceDistribution(const StudyResult& study) {
  std::map<std::pair<std::string, std::vector<int>>, SequenceCount> bySequence;
  for (const ArchitectureResult& r : study.architectures) {
    if (!r.verified) continue;
    for (const ScenarioResult& s : r.scenarios) {
      if (s.kind != Scenario::Kind::Dynamic || !s.ok) continue;
      SequenceCount& entry = bySequence[{s.scenario, s.modesVisited}];
      entry.scenario = s.scenario;
      entry.sequence = s.modesVisited;
      ++entry.count;
      entry.architectures.push_back(r.arch.id);
    }
  }
  std::vector<SequenceCount> out;
  for (auto& item : bySequence) out.push_back(std::move(item.second));
  std::stable_sort(out.begin(), out.end(), [](const SequenceCount& a, const SequenceCount& b) {
    return std::tie(b.count, a.sequence, a.scenario) < std::tie(a.count, b.sequence, b.scenario);
  });
  return out;
}

std::string sequenceText(const std::vector<int>& sequence) {
  std::string out;
  for (int m : sequence) appendItem(out, " -> ", std::to_string(m));
  return out;
}

}  // namespace tmsarch
