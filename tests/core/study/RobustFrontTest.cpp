// The robust front (docs/method.md#robust-front): the aggregation on a
// hand-worked case, the parameter samples, and the pipeline stage on fake
// stages whose results depend on the perturbed parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <mutex>

#include "core/model/ComponentKinds.h"
#include "core/study/ParameterSampling.h"
#include "core/study/ResultsFiles.h"
#include "core/study/RobustFront.h"
#include "core/study/StudyStages.h"
#include "tests/core/study/FakeStages.h"

namespace tmsarch {
namespace {

using testing::fakeIndex;
using testing::FakeStageConfig;
using testing::fakeStages;

// Three architectures at complexity 1, 2, 3 over four samples:
//   sample 0: objectives 3, 2, 1  -> all three on the front
//   sample 1: 1, 2, 3             -> A only
//   sample 2: 2, 1, 1             -> A and B (C is dominated by B)
//   sample 3: -, 4, 2             -> B and C (A has no objective)
TEST(RobustFront, AggregationOfAHandWorkedCase) {
  auto pt = [](double x, std::optional<double> y) { return ObjectivePoint{x, y}; };
  const std::vector<std::vector<ObjectivePoint>> samples = {
      {pt(1, 3), pt(2, 2), pt(3, 1)},
      {pt(1, 1), pt(2, 2), pt(3, 3)},
      {pt(1, 2), pt(2, 1), pt(3, 1)},
      {pt(1, std::nullopt), pt(2, 4), pt(3, 2)},
  };
  const std::vector<Robustness> r = aggregateRobustness(samples);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].onFront, 3);
  EXPECT_EQ(r[1].onFront, 3);
  EXPECT_EQ(r[2].onFront, 2);
  EXPECT_DOUBLE_EQ(r[0].probability, 0.75);
  EXPECT_DOUBLE_EQ(r[1].probability, 0.75);
  EXPECT_DOUBLE_EQ(r[2].probability, 0.5);
  for (const Robustness& a : r) EXPECT_EQ(a.samples, 4);
  // A: objectives {1, 2, 3}; p5 at rank 0.1, p95 at rank 1.9.
  EXPECT_EQ(r[0].withObjective, 3);
  EXPECT_DOUBLE_EQ(*r[0].mean, 2.0);
  EXPECT_DOUBLE_EQ(*r[0].stdDev, std::sqrt(2.0 / 3.0));
  EXPECT_DOUBLE_EQ(*r[0].p5, 1.1);
  EXPECT_DOUBLE_EQ(*r[0].p95, 2.9);
  // B: {1, 2, 2, 4}: mean 2.25, squares 4.75 / 4; p5 at rank 0.15, p95 at 2.85.
  EXPECT_EQ(r[1].withObjective, 4);
  EXPECT_DOUBLE_EQ(*r[1].mean, 2.25);
  EXPECT_DOUBLE_EQ(*r[1].stdDev, std::sqrt(4.75 / 4));
  EXPECT_DOUBLE_EQ(*r[1].p5, 1.15);
  EXPECT_DOUBLE_EQ(*r[1].p95, 3.7);
  // C: {1, 1, 2, 3}.
  EXPECT_DOUBLE_EQ(*r[2].mean, 1.75);
  EXPECT_DOUBLE_EQ(*r[2].p5, 1.0);
  EXPECT_DOUBLE_EQ(*r[2].p95, 2.85);
}

TEST(RobustFront, AnArchitectureWithoutObjectiveInEverySampleHasNoFigures) {
  const std::vector<std::vector<ObjectivePoint>> samples = {{{1.0, std::nullopt}, {2.0, 1.0}},
                                                            {{1.0, std::nullopt}, {2.0, 1.0}}};
  const std::vector<Robustness> r = aggregateRobustness(samples);
  EXPECT_EQ(r[0].onFront, 0);
  EXPECT_EQ(r[0].probability, 0.0);
  EXPECT_EQ(r[0].withObjective, 0);
  EXPECT_FALSE(r[0].mean);
  EXPECT_FALSE(r[0].p95);
  // Equal values give their value and a standard deviation of exactly 0.
  EXPECT_EQ(r[1].probability, 1.0);
  EXPECT_EQ(*r[1].mean, 1.0);
  EXPECT_EQ(*r[1].stdDev, 0.0);
}

TEST(RobustFront, PercentilesInterpolateBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(percentileOfSorted({5}, 95), 5);
  EXPECT_DOUBLE_EQ(percentileOfSorted({0, 10}, 5), 0.5);
  EXPECT_DOUBLE_EQ(percentileOfSorted({0, 10}, 95), 9.5);
  EXPECT_DOUBLE_EQ(percentileOfSorted({0, 10, 20, 30, 40}, 50), 20);
}

// ---- parameter samples ----------------------------------------------------------

Project withSpreads(double s) {
  Project p = defaultProject();
  p.uncertainty.spreads = {s, s, s, s, s};
  return p;
}

TEST(ParameterSampling, ZeroSpreadsChangeNoValue) {
  const Project p = withSpreads(0);
  const Project q = perturbedProject(p, 7, 3);
  ASSERT_EQ(q.components.size(), p.components.size());
  for (std::size_t c = 0; c < p.components.size(); ++c) {
    for (const ParameterSpec& spec : kindParameters(p.components[c].kind))
      EXPECT_EQ(q.components[c].param(std::string(spec.name)), p.components[c].param(std::string(spec.name)))
          << p.components[c].id << " " << spec.name;
    EXPECT_EQ(q.components[c].pump, p.components[c].pump);
  }
  EXPECT_EQ(q.parameters, p.parameters);
}

TEST(ParameterSampling, EveryClassVariesWithinItsBandAndTheRestStays) {
  const Project p = withSpreads(0.1);
  const Project q = perturbedProject(p, 1, 0);
  int ua = 0, mass = 0, capacity = 0, heads = 0;
  auto within = [](double perturbed, double nominal, double s) {
    return perturbed >= nominal * (1 - s) && perturbed <= nominal * (1 + s);
  };
  for (std::size_t c = 0; c < p.components.size(); ++c) {
    const Component& a = p.components[c];
    const Component& b = q.components[c];
    for (const ParameterSpec& spec : kindParameters(a.kind)) {
      const std::string name(spec.name);
      const double nominal = a.param(name), perturbed = b.param(name);
      const bool isUa = name.find("ua") != std::string::npos && name.ends_with("_W_per_K");
      const bool isMass = name.ends_with("mass_kg");
      const bool isCapacity = name.ends_with("_J_per_K");
      if (isUa || isMass || isCapacity) {
        EXPECT_TRUE(within(perturbed, nominal, 0.1)) << a.id << " " << name << " " << perturbed;
        if (perturbed != nominal) (isUa ? ua : isMass ? mass : capacity)++;
      } else {
        EXPECT_EQ(perturbed, nominal) << a.id << " " << name;
      }
    }
    if (a.pump) {
      EXPECT_TRUE(within(b.pump->head_kPa, a.pump->head_kPa, 0.1));
      EXPECT_EQ(b.pump->max_flow_Lpm, a.pump->max_flow_Lpm);
      heads += b.pump->head_kPa != a.pump->head_kPa;
    }
  }
  EXPECT_GT(ua, 5);
  EXPECT_GE(mass, 1);
  EXPECT_GT(capacity, 2);
  EXPECT_GE(heads, 1);
  EXPECT_TRUE(within(q.parameters.vehicle.mass_kg, p.parameters.vehicle.mass_kg, 0.1));
  EXPECT_NE(q.parameters.vehicle.mass_kg, p.parameters.vehicle.mass_kg);
  EXPECT_NE(q.parameters.heatPump.isentropic_efficiency, p.parameters.heatPump.isentropic_efficiency);
  EXPECT_EQ(q.parameters.vehicle.drag_coefficient, p.parameters.vehicle.drag_coefficient);
  EXPECT_EQ(q.parameters.control, p.parameters.control);
}

TEST(ParameterSampling, DrawsDependOnSeedAndSampleOnlyAndOneSpreadLeavesTheOthers) {
  const Project p = withSpreads(0.1);
  EXPECT_EQ(perturbedProject(p, 5, 2), perturbedProject(p, 5, 2));
  EXPECT_NE(perturbedProject(p, 5, 2).parameters.vehicle.mass_kg, perturbedProject(p, 5, 3).parameters.vehicle.mass_kg);
  EXPECT_NE(perturbedProject(p, 5, 2).parameters.vehicle.mass_kg, perturbedProject(p, 6, 2).parameters.vehicle.mass_kg);
  Project noUa = p;
  noUa.uncertainty.spreads.ua = 0;
  EXPECT_EQ(perturbedProject(noUa, 5, 2).parameters.vehicle.mass_kg,
            perturbedProject(p, 5, 2).parameters.vehicle.mass_kg);
  EXPECT_EQ(perturbedProject(noUa, 5, 2).parameters.heatPump, perturbedProject(p, 5, 2).parameters.heatPump);
}

// ---- the study stage on fake stages --------------------------------------------------

// The fake stages with results that follow the perturbed parameters:
// architecture k's energy grows with the vehicle mass in proportion to k and
// its time to comfort with the cabin heater-core UA against k, so the front
// changes from sample to sample. Records the mass each simulation saw.
struct SensitiveStages {
  StudyStages stages;
  std::mutex mutex;
  std::map<std::string, std::vector<double>> massesSeen;  // by architecture, robust runs only
};

void makeSensitive(SensitiveStages& s, const FakeStageConfig& config) {
  s.stages = fakeStages(config);
  auto base = s.stages.simulate;
  s.stages.simulate = [base, &s](const Project& p, const Architecture& a, const PlantNetwork& plant, const Scenario& sc,
                                 const DriveCycle& cycle, const CancelFlag* cancel) {
    ScenarioResult r = base(p, a, plant, sc, cycle, cancel);
    const int k = fakeIndex(a.id);
    const double mass = p.parameters.vehicle.mass_kg / defaultProject().parameters.vehicle.mass_kg;
    const int cab = p.componentIndex("CAB");
    const double ua =
        p.components[cab].param("hx_ua_W_per_K") / defaultProject().components[cab].param("hx_ua_W_per_K");
    r.energy_kWh *= 1 + 4 * k * (mass - 1);
    if (r.tHeat_s) *r.tHeat_s *= std::pow(ua, 6 - 2 * k);
    if (p.parameters.vehicle.mass_kg != defaultProject().parameters.vehicle.mass_kg) {
      std::lock_guard lock(s.mutex);
      s.massesSeen[a.id].push_back(p.parameters.vehicle.mass_kg);
    }
    return r;
  };
}

StudyOptions robustOptions(int samples, int threads) {
  StudyOptions o;
  o.threads = threads;
  o.uncertaintySamples = samples;
  o.uncertaintySeed = 3;
  o.timeSeries = TimeSeriesDetail::None;
  return o;
}

TEST(RobustFrontStudy, ZeroSpreadsPutTheNominalFrontOnTheFrontInEverySampleAndNothingElse) {
  Project p = withSpreads(0);
  FakeStageConfig config;
  config.architectures = 6;
  config.unverified = {"arch-004"};
  SensitiveStages s;
  makeSensitive(s, config);
  const StudyResult r = runStudyWith(s.stages, p, robustOptions(5, 2), {}, nullptr);
  int front = 0;
  for (const ArchitectureResult& a : r.architectures) {
    SCOPED_TRACE(a.arch.id);
    if (!a.verified) {
      EXPECT_FALSE(a.robustness);
      continue;
    }
    ASSERT_TRUE(a.robustness);
    front += a.pareto;
    EXPECT_EQ(a.robustness->samples, 5);
    EXPECT_EQ(a.robustness->probability, a.pareto ? 1.0 : 0.0);
    EXPECT_EQ(a.robustness->onFront, a.pareto ? 5 : 0);
    EXPECT_EQ(a.robustness->withObjective, 5);
    EXPECT_EQ(*a.robustness->mean, *a.objective);
    EXPECT_EQ(*a.robustness->stdDev, 0.0);
    EXPECT_EQ(*a.robustness->p5, *a.objective);
    EXPECT_EQ(*a.robustness->p95, *a.objective);
  }
  EXPECT_GE(front, 1);
}

TEST(RobustFrontStudy, EveryArchitectureOfASampleSeesTheSameParameters) {
  const Project p = withSpreads(0.1);
  FakeStageConfig config;
  std::atomic<int> calls{0};
  config.simulations = &calls;
  SensitiveStages s;
  makeSensitive(s, config);
  const StudyResult r = runStudyWith(s.stages, p, robustOptions(7, 2), {}, nullptr);
  const int objectiveScenarios = static_cast<int>(r.objective.scenarios.size());
  EXPECT_EQ(calls.load(), 5 * static_cast<int>(p.scenarios.size()) + 7 * 5 * objectiveScenarios);
  ASSERT_EQ(s.massesSeen.size(), 5u);
  std::vector<double> first = s.massesSeen.begin()->second;
  std::sort(first.begin(), first.end());
  EXPECT_EQ(first.size(), static_cast<std::size_t>(7 * objectiveScenarios));
  EXPECT_EQ(std::unique(first.begin(), first.end()) - first.begin(), 7);  // one mass per sample
  for (auto& [id, masses] : s.massesSeen) {
    std::sort(masses.begin(), masses.end());
    EXPECT_EQ(masses, s.massesSeen.begin()->second) << id;
  }
}

TEST(RobustFrontStudy, ResultsAreIdenticalForOneAndTwoThreads) {
  const Project p = withSpreads(0.1);
  SensitiveStages one, two;
  makeSensitive(one, {});
  makeSensitive(two, {});
  const StudyResult a = runStudyWith(one.stages, p, robustOptions(20, 1), {}, nullptr);
  const StudyResult b = runStudyWith(two.stages, p, robustOptions(20, 2), {}, nullptr);
  EXPECT_EQ(serializeStudyResults(p, a), serializeStudyResults(p, b));
  EXPECT_EQ(studyResultsCsv(p, a), studyResultsCsv(p, b));
  // The samples moved the front: some architecture was on it only sometimes.
  bool partly = false, spread = false;
  for (const ArchitectureResult& r : a.architectures) {
    ASSERT_TRUE(r.robustness);
    partly |= r.robustness->probability > 0 && r.robustness->probability < 1;
    spread |= *r.robustness->stdDev > 0;
  }
  EXPECT_TRUE(partly);
  EXPECT_TRUE(spread);
}

TEST(RobustFrontStudy, AScreenedStudySamplesOnlyTheArchitecturesThatRanTheFullSuite) {
  const Project p = withSpreads(0.1);
  FakeStageConfig config;
  config.architectures = 8;
  SensitiveStages s;
  makeSensitive(s, config);
  StudyOptions o = robustOptions(3, 2);
  o.screen = 2;
  const StudyResult r = runStudyWith(s.stages, p, o, {}, nullptr);
  int candidates = 0;
  for (const ArchitectureResult& a : r.architectures) {
    EXPECT_EQ(a.robustness.has_value(), a.stage == StudyStage::Full) << a.arch.id;
    candidates += a.robustness.has_value();
  }
  EXPECT_GE(candidates, 2);
  EXPECT_LT(candidates, 8);
  EXPECT_EQ(s.massesSeen.size(), static_cast<std::size_t>(candidates));
}

TEST(RobustFrontStudy, ARunResumedFromTheSampleRecordsSimulatesOnlyTheRestAndEqualsTheWholeRun) {
  const Project p = withSpreads(0.1);
  std::atomic<int> wholeCalls{0};
  FakeStageConfig wholeConfig;
  wholeConfig.simulations = &wholeCalls;
  SensitiveStages whole;
  makeSensitive(whole, wholeConfig);
  // Every candidate and sample is reported once, with the objective scenarios only.
  std::map<std::pair<std::string, int>, std::vector<ScenarioResult>> records;
  StudyCallbacks callbacks;
  callbacks.sampleDone = [&](const std::string& id, int sample, const std::vector<ScenarioResult>& runs) {
    EXPECT_TRUE(records.emplace(std::make_pair(id, sample), runs).second) << id << " " << sample;
  };
  const StudyResult a = runStudyWith(whole.stages, p, robustOptions(6, 2), callbacks, nullptr);
  ASSERT_EQ(records.size(), 6u * 5u);
  for (const auto& [key, runs] : records) {
    ASSERT_EQ(runs.size(), a.objective.scenarios.size());
    for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].scenario, a.objective.scenarios[i]);
    for (const ScenarioResult& r : runs) EXPECT_TRUE(r.series.rows.empty());
  }

  // Resumed with the records of the even samples (and one that does not fit:
  // another scenario list is simulated again).
  std::atomic<int> calls{0};
  FakeStageConfig config;
  config.simulations = &calls;
  SensitiveStages resumedStages;
  makeSensitive(resumedStages, config);
  StudyOptions o = robustOptions(6, 2);
  int asked = 0, given = 0;
  o.previousSampleRuns = [&](const std::string& id, int sample) -> std::optional<std::vector<ScenarioResult>> {
    ++asked;
    if (sample % 2) return std::nullopt;
    std::vector<ScenarioResult> runs = records.at({id, sample});
    if (id == "arch-001" && sample == 0) runs.pop_back();
    if (runs.size() == records.at({id, sample}).size()) ++given;
    return runs;
  };
  int reported = 0;
  StudyCallbacks again;
  again.sampleDone = [&](const std::string&, int, const std::vector<ScenarioResult>&) { ++reported; };
  const StudyResult b = runStudyWith(resumedStages.stages, p, o, again, nullptr);
  EXPECT_EQ(asked, 6 * 5);
  EXPECT_EQ(given, 3 * 5 - 1);
  EXPECT_EQ(reported, 6 * 5 - given);
  const int objectiveScenarios = static_cast<int>(a.objective.scenarios.size());
  EXPECT_EQ(wholeCalls.load() - calls.load(), given * objectiveScenarios);
  EXPECT_EQ(serializeStudyResults(p, a), serializeStudyResults(p, b));
  EXPECT_EQ(studyResultsCsv(p, a), studyResultsCsv(p, b));
}

TEST(RobustFrontStudy, WithoutSamplesTheResultsCarryNoRobustFront) {
  const Project p = defaultProject();
  const StudyResult r = runStudyWith(fakeStages({}), p, {}, {}, nullptr);
  for (const ArchitectureResult& a : r.architectures) EXPECT_FALSE(a.robustness);
  const std::string json = serializeStudyResults(p, r);
  EXPECT_EQ(json.find("robustness"), std::string::npos);
  EXPECT_EQ(json.find("uncertainty"), std::string::npos);
  EXPECT_EQ(studyResultsCsv(p, r).find("p_pareto"), std::string::npos);
}

}  // namespace
}  // namespace tmsarch
