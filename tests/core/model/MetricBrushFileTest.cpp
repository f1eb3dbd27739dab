// Brushed ranges of the parallel-coordinates view, saved with the project
// (docs/method.md#exploring-the-metrics).
#include <gtest/gtest.h>

#include "core/model/ProjectFile.h"
#include "tests/core/model/ProjectTestSupport.h"

namespace tmsarch {
namespace {

using testing::hasProblem;
using testing::ojson;
using testing::problemsAfter;

Project brushedProject() {
  Project p = defaultProject();
  p.brushes = {{"objective", 0.125, 0.75}, {"weighted_energy", 1.5, 2.25}};
  return p;
}

TEST(MetricBrushFile, BrushesRoundTripByMetricKeyAndBounds) {
  const Project p = brushedProject();
  const std::string text = serializeProject(p);
  const Project back = parseProject(text, "p.json");
  ASSERT_EQ(back.brushes.size(), 2u);
  EXPECT_EQ(back.brushes[0].metric, "objective");
  EXPECT_EQ(back.brushes[0].min, 0.125);
  EXPECT_EQ(back.brushes[0].max, 0.75);
  EXPECT_EQ(back.brushes[1].metric, "weighted_energy");
  EXPECT_EQ(back.brushes[1].min, 1.5);
  EXPECT_EQ(back.brushes[1].max, 2.25);
  EXPECT_EQ(back, p);
  EXPECT_EQ(serializeProject(back), text);  // byte-identical the second time
}

TEST(MetricBrushFile, BrushesAreWrittenAsAnArrayOfMetricMinMax) {
  const ojson doc = ojson::parse(serializeProject(brushedProject()));
  ASSERT_TRUE(doc.contains("brushes"));
  EXPECT_EQ(doc["brushes"].dump(), R"([{"metric":"objective","min":0.125,"max":0.75},)"
                                   R"({"metric":"weighted_energy","min":1.5,"max":2.25}])");
}

TEST(MetricBrushFile, AProjectWithoutBrushesHasNoBrushesKey) {
  // So that files written before brushes existed read and write unchanged.
  EXPECT_EQ(serializeProject(defaultProject()).find("\"brushes\""), std::string::npos);
  EXPECT_TRUE(parseProject(serializeProject(defaultProject()), "p.json").brushes.empty());
}

TEST(MetricBrushFile, BrushesAreNoStudyInput) {
  const Project p = brushedProject();
  EXPECT_FALSE(p == defaultProject());
  EXPECT_TRUE(sameStudyInputs(p, defaultProject()));
  Project other = p;
  other.study.seed = 7;
  EXPECT_FALSE(sameStudyInputs(p, other));
}

TEST(MetricBrushFile, UnknownMetricKeyIsNamedWithTheClosestKey) {
  auto ds = problemsAfter([](ojson& d) { d["brushes"] = ojson::parse(R"([{"metric":"objectiv","min":0,"max":1}])"); });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/brushes/0/metric", "unknown metric \"objectiv\" in a brushed range"));
  EXPECT_NE(ds[0].fix.find("did you mean \"objective\"?"), std::string::npos) << ds[0].fix;
  EXPECT_NE(ds[0].fix.find("weighted_battery_rise"), std::string::npos) << ds[0].fix;
  EXPECT_EQ(ds[0].file, "p.json");
}

TEST(MetricBrushFile, AProjectWithAnUnknownKeyStillOpensForEditing) {
  ojson d = testing::defaultProjectDocument();
  d["brushes"] = ojson::parse(R"([{"metric":"mass","min":0,"max":1}])");
  const LoadedProject loaded = parseProjectForEditing(d.dump(2), "p.json");
  ASSERT_EQ(loaded.project.brushes.size(), 1u);
  EXPECT_TRUE(hasProblem(loaded.problems, "/brushes/0/metric", "unknown metric \"mass\""));
}

TEST(MetricBrushFile, EmptyRangeAndSecondRangeOnAMetricAreProblems) {
  auto ds = problemsAfter([](ojson& d) {
    d["brushes"] = ojson::parse(R"([{"metric":"valves","min":3,"max":2},{"metric":"valves","min":0,"max":9}])");
  });
  ASSERT_EQ(ds.size(), 2u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/brushes/0", "the brushed range is empty (min > max)"));
  EXPECT_TRUE(hasProblem(ds, "/brushes/1/metric", "a second brushed range on \"valves\""));
}

TEST(MetricBrushFile, BrushShapeProblemsAreLocated) {
  auto ds = problemsAfter([](ojson& d) {
    d["brushes"] = ojson::parse(R"([{"metric":"valves","min":0,"max":2,"colour":"red"},{"metric":"valves"},7])");
  });
  EXPECT_TRUE(hasProblem(ds, "/brushes/0/colour", "unknown key \"colour\"")) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/brushes/1/min", "missing \"min\"")) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/brushes/2", "expected an object")) << testing::describe(ds);
}

}  // namespace
}  // namespace tmsarch
