// Scenarios select the shipped schedules by name (docs/method.md#test-cases).

#include <gtest/gtest.h>

#include "core/model/CycleNames.h"
#include "tests/core/model/ProjectTestSupport.h"

namespace tmsarch {
namespace {

using testing::hasProblem;
using testing::ojson;
using testing::problemsAfter;

TEST(CycleNames, MatchWithoutRegardToCaseAndGiveTheCanonicalSpelling) {
  EXPECT_EQ(canonicalCycleName("us06"), "US06");
  EXPECT_EQ(canonicalCycleName("WLTC3B"), "WLTC3b");
  EXPECT_EQ(canonicalCycleName("Default"), "default");
  EXPECT_EQ(canonicalCycleName("US06.csv"), std::nullopt);
  EXPECT_EQ(canonicalCycleName("cycles/UDDS"), std::nullopt);
}

TEST(CycleNames, ABareWordHasNoFolderAndNoExtension) {
  EXPECT_TRUE(isBareCycleWord("US6"));
  EXPECT_FALSE(isBareCycleWord("us6.csv"));
  EXPECT_FALSE(isBareCycleWord("./us6"));
  EXPECT_FALSE(isBareCycleWord("c:\\cycles\\us6"));
  EXPECT_FALSE(isBareCycleWord(""));
}

TEST(CycleNames, EveryNameAndAnyCaseIsAValidScenarioCycle) {
  for (const char* name : {"US06", "us06", "UDDS", "hwfet", "WLTC3b", "wltc3B", "default"}) {
    auto ds = problemsAfter([&](ojson& d) { d["scenarios"][12]["cycle"] = name; });
    EXPECT_TRUE(ds.empty()) << name << ": " << testing::describe(ds);
  }
}

TEST(CycleNames, AnUnknownNameIsLocatedWithTheClosestAndEveryName) {
  auto ds = problemsAfter([](ojson& d) { d["scenarios"][12]["cycle"] = "US6"; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/scenarios/12/cycle", "unknown drive cycle \"US6\""));
  EXPECT_EQ(ds[0].fix,
            "did you mean \"US06\"? use a built-in cycle (default, UDDS, HWFET, US06, WLTC3b, any case) or the path of "
            "a cycle file with its extension, e.g. \"cycles/US6.csv\"");
  ds = problemsAfter([](ojson& d) { d["scenarios"][0]["cycle"] = "wltc3"; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_EQ(ds[0].fix.rfind("did you mean \"WLTC3b\"? ", 0), 0u) << ds[0].fix;
  ds = problemsAfter([](ojson& d) { d["scenarios"][0]["cycle"] = "artemis"; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_EQ(ds[0].fix.rfind("use a built-in cycle (", 0), 0u) << "nothing is close: " << ds[0].fix;
}

TEST(CycleNames, AFilePathIsNoNameAndTheValidatorLeavesItToTheLoader) {
  auto ds = problemsAfter([](ojson& d) { d["scenarios"][0]["cycle"] = "cycles/us6.csv"; });
  EXPECT_TRUE(ds.empty()) << testing::describe(ds);
}

}  // namespace
}  // namespace tmsarch
