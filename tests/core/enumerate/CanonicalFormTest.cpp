#include <gtest/gtest.h>

#include "core/enumerate/CanonicalForm.h"
#include "core/enumerate/Enumerator.h"
#include "core/model/ProjectFile.h"
#include "tests/core/enumerate/EnumerateTestSupport.h"

namespace tmsarch {
namespace {

std::vector<Architecture> paperRun() {
  EnumerationOptions o;
  o.sequences = 150;
  o.threads = 2;
  return enumerateArchitectures(defaultProject(), o).architectures;
}

TEST(CanonicalForm, AgreesWithBoostIsomorphismOnRelabelledCopiesAndDistinctPairs) {
  const auto archs = paperRun();
  ASSERT_GT(archs.size(), 5u);
  for (std::size_t i = 0; i < archs.size(); ++i) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Architecture copy = test::relabelled(archs[i], seed * 1000 + i);
      EXPECT_EQ(canonicalForm(copy).encoding, canonicalForm(archs[i]).encoding) << archs[i].id;
      EXPECT_TRUE(test::boostIsomorphic(copy, archs[i])) << archs[i].id;
    }
  }
  // The unique architectures are pairwise non-isomorphic.
  for (std::size_t i = 0; i < archs.size(); ++i)
    for (std::size_t j = i + 1; j < archs.size(); ++j) {
      EXPECT_NE(archs[i].canonicalForm, archs[j].canonicalForm);
      EXPECT_FALSE(test::boostIsomorphic(archs[i], archs[j])) << archs[i].id << " " << archs[j].id;
    }
}

Architecture twoComponents(const std::vector<std::pair<int, int>>& lines) {
  Architecture a;
  a.nodes = {{ArchNode::Kind::Component, 0}, {ArchNode::Kind::Component, 1}, {}, {}};
  for (auto [u, v] : lines) a.lines.push_back({u, v, false, 1.0});
  return a;
}

// Parallel lines count: the same simple support with a different line
// doubled is a different architecture, and so is swapping the components.
TEST(CanonicalForm, DistinguishesMultiplicityAndComponentColours) {
  // Nodes 0 = component 0, 1 = component 1, 2 and 3 junctions.
  auto base = std::vector<std::pair<int, int>>{{0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  auto doubledJJ = base;
  doubledJJ.push_back({2, 3});
  auto doubledCJ = base;
  doubledCJ.push_back({1, 2});
  const auto x = twoComponents(doubledJJ), y = twoComponents(doubledCJ);
  EXPECT_NE(canonicalForm(x).encoding, canonicalForm(y).encoding);
  EXPECT_FALSE(test::boostIsomorphic(x, y));
  EXPECT_NE(canonicalForm(x).encoding, canonicalForm(twoComponents(base)).encoding);

  // Component 0 doubled to junction 2 vs component 1 doubled: mirror images
  // that differ only by which component is where.
  auto c0 = twoComponents({{0, 2}, {0, 2}, {1, 3}, {2, 3}});
  auto c1 = twoComponents({{1, 2}, {1, 2}, {0, 3}, {2, 3}});
  EXPECT_NE(canonicalForm(c0).encoding, canonicalForm(c1).encoding);
  EXPECT_FALSE(test::boostIsomorphic(c0, c1));
  // ...while swapping the two junctions is an isomorphism.
  auto c0swapped = twoComponents({{0, 3}, {0, 3}, {1, 2}, {3, 2}});
  EXPECT_EQ(canonicalForm(c0).encoding, canonicalForm(c0swapped).encoding);
  EXPECT_EQ(canonicalForm(c0).digest, canonicalForm(c0swapped).digest);
  EXPECT_EQ(canonicalForm(c0).digest.size(), 32u);
}

}  // namespace
}  // namespace tmsarch
