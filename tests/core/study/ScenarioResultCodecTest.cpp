#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/study/ResultsFiles.h"
#include "core/study/ScenarioResultCodec.h"
#include "tests/core/study/SyntheticStudy.h"

namespace tmsarch {
namespace {

ScenarioResult runWithEverything() {
  ScenarioResult s;
  s.scenario = "dynamic-winter";
  s.kind = Scenario::Kind::Dynamic;
  s.mode = 0;
  s.ok = true;
  s.deltaT_cabin_K = 0.1 + 0.2;  // not a short decimal: bits must survive
  s.energy_kWh = std::numeric_limits<double>::quiet_NaN();
  s.auditResidual = -std::numeric_limits<double>::infinity();
  s.tHeat_s = 901.25;
  s.modesVisited = {1, 2, 6};
  s.finalSoc = 0.7999999999999999;
  s.breakdown.ambientLoss_kWh = 1e-300;
  ModeMetrics m;
  m.mode = 2;
  m.groups = {{{"LCC", "CAB"}, "LCC", 12.5, 12.0, 0.5}};
  m.meanCop = 2.75;
  s.modes = {m};
  s.rhsEvaluations = 123456789012;
  s.solverSteps = 42;
  s.series.columns = {seriesColumn(Signal::Time), seriesColumn(Signal::LumpTemperature, "BAT", 9.5e5)};
  s.series.rows = {{0, 20.0}, {1, 20.000001}};
  return s;
}

TEST(ScenarioResultCodec, RoundTripIsExactToTheBit) {
  const std::vector<ScenarioResult> runs = {runWithEverything(), ScenarioResult{}};
  const std::string bytes = encodeArchitectureRuns("arch-017", runs);
  const DecodedArchitectureRuns back = decodeArchitectureRuns(bytes);
  EXPECT_EQ(back.archId, "arch-017");
  ASSERT_EQ(back.runs.size(), 2u);
  const ScenarioResult& s = back.runs[0];
  EXPECT_EQ(s.scenario, "dynamic-winter");
  EXPECT_EQ(s.kind, Scenario::Kind::Dynamic);
  EXPECT_EQ(s.deltaT_cabin_K, 0.1 + 0.2);
  EXPECT_TRUE(std::isnan(s.energy_kWh));
  EXPECT_EQ(s.auditResidual, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.tHeat_s, 901.25);
  EXPECT_FALSE(back.runs[1].tHeat_s.has_value());
  EXPECT_EQ(s.modesVisited, (std::vector<int>{1, 2, 6}));
  EXPECT_EQ(s.finalSoc, 0.7999999999999999);
  EXPECT_EQ(s.breakdown.ambientLoss_kWh, 1e-300);
  EXPECT_EQ(s.modes, runs[0].modes);
  EXPECT_EQ(s.rhsEvaluations, 123456789012);
  EXPECT_EQ(s.series.columns.size(), 2u);
  EXPECT_EQ(s.series.columns[1].subject, "BAT");
  EXPECT_EQ(s.series.columns[1].capacity_J_per_K, 9.5e5);
  EXPECT_EQ(s.series.rows, runs[0].series.rows);
  EXPECT_EQ(encodeArchitectureRuns(back.archId, back.runs), bytes);
}

// A study whose results went through the codec writes the same results.json.
TEST(ScenarioResultCodec, ResultsFileUnchangedByTheRoundTrip) {
  const Project p = defaultProject();
  const StudyResult study = testing::syntheticStudy(p);
  StudyResult copy = study;
  for (ArchitectureResult& r : copy.architectures)
    r.scenarios = decodeArchitectureRuns(encodeArchitectureRuns(r.arch.id, r.scenarios)).runs;
  EXPECT_EQ(serializeStudyResults(p, copy), serializeStudyResults(p, study));
}

TEST(ScenarioResultCodec, BytesCutShortOrLeftOverAreRefused) {
  const std::string bytes = encodeArchitectureRuns("arch-001", {runWithEverything()});
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, bytes.size() / 2, bytes.size() - 1})
    EXPECT_THROW(decodeArchitectureRuns(bytes.substr(0, cut)), std::runtime_error) << cut;
  EXPECT_THROW(decodeArchitectureRuns(bytes + "x"), std::runtime_error);
}

}  // namespace
}  // namespace tmsarch
