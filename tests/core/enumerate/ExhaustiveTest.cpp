#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <numeric>
#include <set>
#include <unordered_set>

#include "EnumerateTestSupport.h"
#include "enumerate/CanonicalForm.h"
#include "enumerate/Enumerator.h"
#include "enumerate/Reduction.h"
#include "enumerate/SequenceRunner.h"
#include "model/ProjectFile.h"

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
