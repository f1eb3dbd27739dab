#include <gtest/gtest.h>

#include "core/enumerate/Enumerator.h"
#include "core/model/ModeAnalysis.h"
#include "core/model/ProjectFile.h"
#include "tests/core/enumerate/EnumerateTestSupport.h"

namespace tmsarch {
namespace {

// Every architecture of the paper-sized run: each mode's preserved lines
// hold, for every heat transfer, a cycle through both ends inside the
// allowed set (the pump is an end), and groups of a mode share no node.
TEST(Routing, DefaultRunSatisfiesCycleConditionInEveryMode) {
  EnumerationOptions o;  // 150 sequences, policy random
  o.threads = 2;
  auto r = enumerateArchitectures(defaultProject(), o);
  ASSERT_FALSE(r.architectures.empty());
  EXPECT_EQ(r.sequencesExplored, 150);
  for (const auto& a : r.architectures) {
    auto problems = test::routingProblems(defaultProject(), a);
    EXPECT_TRUE(problems.empty()) << a.id << ": " << (problems.empty() ? "" : problems.front());
    EXPECT_EQ(a.origin.sequence.size(), 13u);
    for (const auto& l : a.lines) EXPECT_FALSE(l.valve);
    for (const auto& m : a.modes) EXPECT_TRUE(m.closedValves.empty());
    for (std::size_t c = 0; c < defaultProject().components.size(); ++c) {
      EXPECT_EQ(test::componentDegree(a, static_cast<int>(c)), 2) << a.id;
    }
  }
  // Reduced form: no junction of degree below 3.
  for (const auto& a : r.architectures) {
    std::vector<int> degree(a.nodes.size(), 0);
    for (const auto& l : a.lines) ++degree[l.a], ++degree[l.b];
    for (std::size_t x = 0; x < a.nodes.size(); ++x) {
      if (a.nodes[x].kind != ArchNode::Kind::Junction) continue;
      EXPECT_GE(degree[x], 3) << a.id;
    }
  }
  // The discovery curve ends at the unique count and never decreases.
  ASSERT_FALSE(r.discovery.empty());
  EXPECT_EQ(r.discovery.back().explored, 150);
  EXPECT_EQ(r.discovery.back().unique, static_cast<std::int64_t>(r.architectures.size()));
  for (std::size_t i = 1; i < r.discovery.size(); ++i) {
    EXPECT_GT(r.discovery[i].explored, r.discovery[i - 1].explored);
    EXPECT_GE(r.discovery[i].unique, r.discovery[i - 1].unique);
  }
}

// The origin of an architecture rebuilds it.
TEST(Routing, OriginReplaysToTheSameArchitecture) {
  EnumerationOptions o;
  o.sequences = 30;
  o.threads = 1;
  for (auto policy : {BranchPolicy::Random, BranchPolicy::First}) {
    o.policy = policy;
    auto r = enumerateArchitectures(defaultProject(), o);
    for (const auto& a : r.architectures) {
      auto again = architectureFromSequence(defaultProject(), a.origin.sequence, policy, a.origin.seed);
      again.id = a.id;
      EXPECT_EQ(again, a) << a.id;
    }
  }
}

}  // namespace
}  // namespace tmsarch
