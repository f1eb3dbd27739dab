#include <gtest/gtest.h>

#include "core/study/ModeSequences.h"

namespace tmsarch {
namespace {

ScenarioResult run(const std::string& scenario, Scenario::Kind kind, std::vector<int> modes, bool ok = true) {
  ScenarioResult r;
  r.scenario = scenario;
  r.kind = kind;
  r.ok = ok;
  r.modesVisited = std::move(modes);
  return r;
}

ArchitectureResult arch(const std::string& id, bool verified, std::vector<ScenarioResult> runs) {
  ArchitectureResult a;
  a.arch.id = id;
  a.verified = verified;
  a.scenarios = std::move(runs);
  return a;
}

TEST(ModeSequences, CountsVerifiedSuccessfulDynamicRunsByCountThenSequence) {
  const auto D = Scenario::Kind::Dynamic, F = Scenario::Kind::Fixed;
  StudyResult study;
  study.architectures = {
      arch("A", true, {run("fixed-mode-2", F, {2}), run("dyn", D, {1, 2, 6})}),
      arch("B", true, {run("dyn", D, {1, 3})}),
      arch("C", true, {run("dyn", D, {1, 2, 6})}),
      arch("D", false, {run("dyn", D, {1, 2, 6})}),  // not verified: left out
      arch("E", true, {run("dyn", D, {1}, false)}),  // failed run: left out
      arch("F", true, {run("dyn", D, {1, 2})}),
      arch("G", true, {run("dyn", D, {1, 2, 6}), run("dyn-2", D, {1, 2})}),
  };
  const std::vector<SequenceCount> expected = {
      {"dyn", {1, 2, 6}, 3, {"A", "C", "G"}},
      {"dyn", {1, 2}, 1, {"F"}},
      {"dyn-2", {1, 2}, 1, {"G"}},  // same count and sequence: by scenario
      {"dyn", {1, 3}, 1, {"B"}},
  };
  EXPECT_EQ(modeSequenceDistribution(study), expected);
}

TEST(ModeSequences, EmptyStudyHasNoSequencesAndTextJoinsWithArrows) {
  EXPECT_TRUE(modeSequenceDistribution(StudyResult{}).empty());
  EXPECT_EQ(sequenceText({1, 2, 6}), "1 -> 2 -> 6");
  EXPECT_EQ(sequenceText({}), "");
}

}  // namespace
}  // namespace tmsarch
