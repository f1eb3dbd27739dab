#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <numeric>
#include <set>
#include <unordered_set>

#include "core/enumerate/CanonicalForm.h"
#include "core/enumerate/Enumerator.h"
#include "core/enumerate/Reduction.h"
#include "core/enumerate/SequenceRunner.h"
#include "core/model/ProjectFile.h"
#include "tests/core/enumerate/EnumerateTestSupport.h"

namespace tmsarch {
namespace {

// Every order of the modes, and in each order every minimum augmentation of
// every edge (no memoization): the canonical forms of the final graphs.
std::set<std::string> bruteForce(const Project& p) {
  EnumerationContext ctx(p, "test");
  std::set<std::string> forms;
  std::unordered_set<PortGraph, PortGraphHash> leaves;  // canonical form once per labelled graph
  std::vector<int> order(p.modes.size());
  std::iota(order.begin(), order.end(), 0);
  std::function<void(SequenceRun, std::vector<int>)> go = [&](SequenceRun run, std::vector<int> remaining) {
    if (remaining.empty()) {
      if (!leaves.insert(run.graph).second) return;
      forms.insert(canonicalForm(reduceArchitecture(p, ctx.analyses, run.graph, run.routings)).encoding);
      return;
    }
    const int m = remaining.front();
    remaining.erase(remaining.begin());
    for (auto& outcome : ctx.routers[m].routeAll(run.graph)) {
      SequenceRun next{outcome.graph, run.routings, run.order};
      next.routings.push_back(outcome.routing);
      std::vector<int> rest = remaining;
      if (outcome.addedLines) dropEnabledModes(ctx, next, rest);
      go(next, rest);
    }
  };
  do {
    SequenceRun root{ctx.initialGraph(), {}, {}};
    go(root, order);
  } while (std::next_permutation(order.begin(), order.end()));
  return forms;
}

std::set<std::string> formsOf(const EnumerationResult& r) {
  std::set<std::string> out;
  for (const auto& a : r.architectures) out.insert(canonicalForm(a).encoding);
  return out;
}

class ExhaustiveEqualsBruteForce : public ::testing::TestWithParam<std::vector<int>> {};

TEST_P(ExhaustiveEqualsBruteForce, OnModeSubset) {
  const Project p = test::withModes(defaultProject(), GetParam());
  EnumerationOptions o;
  o.exhaustive = true;
  o.policy = BranchPolicy::All;
  auto r = enumerateArchitectures(p, o);
  ASSERT_TRUE(r.completed);
  const auto expected = bruteForce(p);
  EXPECT_EQ(formsOf(r), expected);
  EXPECT_EQ(r.architectures.size(), expected.size());
  for (const auto& a : r.architectures) {
    EXPECT_TRUE(test::routingProblems(p, a).empty()) << a.id;
    EXPECT_EQ(a.origin.policy, "exhaustive");
    EXPECT_EQ(a.origin.sequence.size(), GetParam().size());
  }
  // Memoizing up to port swaps is not exact in general; on these subsets it
  // finds the same architectures from far fewer states.
  o.symmetryMemo = true;
  auto reduced = enumerateArchitectures(p, o);
  EXPECT_TRUE(reduced.completed);
  EXPECT_EQ(formsOf(reduced), expected);
  EXPECT_LT(reduced.statesExplored, r.statesExplored);
  o.symmetryMemo = false;
  // Sampling with `random` and `first` only ever finds architectures of the exhaustive set.
  o.exhaustive = false;
  o.sequences = 12;
  for (auto policy : {BranchPolicy::Random, BranchPolicy::First, BranchPolicy::All}) {
    o.policy = policy;
    auto sampled = formsOf(enumerateArchitectures(p, o));
    EXPECT_TRUE(std::includes(expected.begin(), expected.end(), sampled.begin(), sampled.end())) << policyName(policy);
  }
}

INSTANTIATE_TEST_SUITE_P(DefaultModes, ExhaustiveEqualsBruteForce,
                         ::testing::Values(std::vector<int>{1, 5, 12}, std::vector<int>{3, 8}, std::vector<int>{4, 9},
                                           std::vector<int>{6, 10}, std::vector<int>{5, 7, 12},
                                           std::vector<int>{2, 11}));

TEST(Exhaustive, StateBudgetStopsAndSaysSo) {
  EnumerationOptions o;
  o.exhaustive = true;
  o.policy = BranchPolicy::All;
  o.maxStates = 50;
  auto r = enumerateArchitectures(defaultProject(), o);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.statesExplored, 50);
  ASSERT_FALSE(r.discovery.empty());
  EXPECT_EQ(r.discovery.back().explored, 50);
}

// Swapping the ports of any components gives the same normalized graph.
TEST(Exhaustive, PortSwapNormalizationIsInvariant) {
  PortGraph g(4);
  g.addLine(0, 2);
  g.addLine(1, 5);
  g.addLine(3, 6);
  g.addLine(4, 7);
  g.addLine(0, 7);
  // The same graph with the ports of components 1 and 3 swapped.
  auto swap = [](int j) { return (j >> 1) == 1 || (j >> 1) == 3 ? j ^ 1 : j; };
  PortGraph h(4);
  for (auto [u, v] : std::vector<std::pair<int, int>>{{0, 2}, {1, 5}, {3, 6}, {4, 7}, {0, 7}})
    h.addLine(swap(u), swap(v));
  EXPECT_FALSE(g == h);
  EXPECT_EQ(portSwapNormalized(g), portSwapNormalized(h));
  EXPECT_EQ(portSwapNormalized(g).lineCount(), 5);
  PortGraph other = g;
  other.addLine(2, 5);
  EXPECT_FALSE(portSwapNormalized(other) == portSwapNormalized(g));
}

TEST(Exhaustive, CancelStops) {
  CancelFlag cancel{true};
  EnumerationOptions o;
  o.exhaustive = true;
  auto r = enumerateArchitectures(defaultProject(), o, {}, &cancel);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.statesExplored, 0);
}

}  // namespace
}  // namespace tmsarch
