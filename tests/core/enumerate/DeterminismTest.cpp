#include <gtest/gtest.h>

#include "core/enumerate/Enumerator.h"
#include "core/model/ArchitectureFile.h"
#include "core/model/ProjectFile.h"

namespace tmsarch {
namespace {

std::vector<std::string> files(const EnumerationResult& r) {
  std::vector<std::string> out;
  for (const auto& a : r.architectures) out.push_back(serializeArchitecture(defaultProject(), a));
  return out;
}

TEST(Determinism, SameSeedSameOutputAndThreadCountDoesNotMatter) {
  EnumerationOptions o;
  o.sequences = 300;  // more than one merge chunk
  o.seed = 42;
  o.threads = 1;
  auto one = enumerateArchitectures(defaultProject(), o);
  auto again = enumerateArchitectures(defaultProject(), o);
  o.threads = 2;
  auto two = enumerateArchitectures(defaultProject(), o);
  EXPECT_EQ(files(one), files(again));
  EXPECT_EQ(files(one), files(two));
  EXPECT_EQ(one.architectures, two.architectures);
  ASSERT_EQ(one.discovery.size(), two.discovery.size());
  for (std::size_t i = 0; i < one.discovery.size(); ++i) {
    EXPECT_EQ(one.discovery[i].explored, two.discovery[i].explored);
    EXPECT_EQ(one.discovery[i].unique, two.discovery[i].unique);
  }
  for (std::size_t i = 0; i < one.architectures.size(); ++i) {
    std::string number = std::to_string(i + 1);
    EXPECT_EQ(one.architectures[i].id,
              "arch-" + std::string(3 - std::min<std::size_t>(3, number.size()), '0') + number);
  }

  o.seed = 43;
  auto other = enumerateArchitectures(defaultProject(), o);
  EXPECT_NE(one.architectures.front().origin.sequence, other.architectures.front().origin.sequence);
}

TEST(Determinism, FilesRoundTrip) {
  EnumerationOptions o;
  o.sequences = 40;
  o.threads = 2;
  auto r = enumerateArchitectures(defaultProject(), o);
  for (const auto& a : r.architectures) {
    auto text = serializeArchitecture(defaultProject(), a);
    auto back = parseArchitecture(defaultProject(), text, "mem");
    EXPECT_EQ(back, a) << a.id;
  }
}

TEST(Determinism, CancelStopsSampling) {
  CancelFlag cancel{true};
  EnumerationOptions o;
  o.sequences = 1000;
  auto r = enumerateArchitectures(defaultProject(), o, {}, &cancel);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.sequencesExplored, 0);
}

}  // namespace
}  // namespace tmsarch
