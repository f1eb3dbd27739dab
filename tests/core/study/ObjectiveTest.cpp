#include <gtest/gtest.h>

#include "core/study/Objective.h"

namespace tmsarch {
namespace {

Project projectWith(std::vector<Scenario> scenarios) {
  Project p;
  p.scenarios = std::move(scenarios);
  return p;
}

Scenario scenario(const std::string& name, Scenario::Kind kind, double weight = 1, double duration = 600) {
  Scenario s;
  s.name = name;
  s.kind = kind;
  s.weight = weight;
  s.duration_s = duration;
  return s;
}

ScenarioResult result(const std::string& name, double energy, std::optional<double> tHeat, bool ok = true) {
  ScenarioResult r;
  r.scenario = name;
  r.ok = ok;
  r.energy_kWh = energy;
  r.tHeat_s = tHeat;
  return r;
}

TEST(Objective, DynamicScenariosAreTheObjectiveScenarios) {
  Project p = projectWith({scenario("fixed-1", Scenario::Kind::Fixed), scenario("dyn", Scenario::Kind::Dynamic)});
  EXPECT_EQ(objectiveScenarios(p), std::vector<std::string>({"dyn"}));
  Project fixedOnly = projectWith({scenario("a", Scenario::Kind::Fixed), scenario("b", Scenario::Kind::Fixed)});
  EXPECT_EQ(objectiveScenarios(fixedOnly), std::vector<std::string>({"a", "b"}));
}

TEST(Objective, Eq9OnAHandCase) {
  // Three architectures in one dynamic test of 600 s:
  //   E = 2, 4, 1 kWh; t_heat = 100 s, 50 s, not reached (counts 600 s).
  //   max E = 4, max t = 600:
  //   j1 = 2/4 + 100/600 = 0.666667, j2 = 4/4 + 50/600 = 1.083333, j3 = 1/4 + 600/600 = 1.25
  Project p = projectWith({scenario("fixed", Scenario::Kind::Fixed), scenario("dyn", Scenario::Kind::Dynamic)});
  ObjectiveDefinition def;
  def.scenarios = objectiveScenarios(p);
  std::vector<std::optional<ObjectiveTerms>> terms = {
      objectiveTerms(p, def, {result("fixed", 99, 1.0), result("dyn", 2, 100.0)}),
      objectiveTerms(p, def, {result("fixed", 99, 1.0), result("dyn", 4, 50.0)}),
      objectiveTerms(p, def, {result("fixed", 99, 1.0), result("dyn", 1, std::nullopt)}),
  };
  ASSERT_TRUE(terms[2]);
  EXPECT_EQ(terms[2]->notReached, 1);
  EXPECT_DOUBLE_EQ(terms[2]->tHeat_s, 600);
  auto j = performanceObjectives(terms, def);
  EXPECT_DOUBLE_EQ(def.maxEnergy_kWh, 4);
  EXPECT_DOUBLE_EQ(def.maxTHeat_s, 600);
  EXPECT_NEAR(*j[0], 2.0 / 4 + 100.0 / 600, 1e-12);
  EXPECT_NEAR(*j[1], 1.0 + 50.0 / 600, 1e-12);
  EXPECT_NEAR(*j[2], 0.25 + 1.0, 1e-12);
}

TEST(Objective, WeightsScaleEachScenarioAndFailuresAreExcluded) {
  // Two dynamic scenarios, weights 2 and 1: E = 2*E1 + E2, t = 2*t1 + t2.
  Project p = projectWith(
      {scenario("cold", Scenario::Kind::Dynamic, 2.0, 1800), scenario("mild", Scenario::Kind::Dynamic, 1.0, 900)});
  ObjectiveDefinition def;
  def.scenarios = objectiveScenarios(p);
  auto a = objectiveTerms(p, def, {result("cold", 3, 300.0), result("mild", 1, std::nullopt)});
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->energy_kWh, 7);
  EXPECT_DOUBLE_EQ(a->tHeat_s, 2 * 300.0 + 900);
  auto failed = objectiveTerms(p, def, {result("cold", 100, 1.0), result("mild", 1, 1.0, false)});
  EXPECT_FALSE(failed);
  auto missing = objectiveTerms(p, def, {result("cold", 1, 1.0)});
  EXPECT_FALSE(missing);
  // The failed architecture neither gets an objective nor enters the maxima.
  auto j = performanceObjectives({a, failed}, def);
  EXPECT_DOUBLE_EQ(def.maxEnergy_kWh, 7);
  EXPECT_NEAR(*j[0], 2.0, 1e-12);
  EXPECT_FALSE(j[1]);
}

TEST(Objective, ZeroMaximaContributeNothing) {
  Project p = projectWith({scenario("dyn", Scenario::Kind::Dynamic)});
  ObjectiveDefinition def;
  def.scenarios = objectiveScenarios(p);
  auto t = objectiveTerms(p, def, {result("dyn", 0, 0.0)});
  auto j = performanceObjectives({t, t}, def);
  EXPECT_DOUBLE_EQ(*j[0], 0);
  EXPECT_DOUBLE_EQ(*j[1], 0);
}

}  // namespace
}  // namespace tmsarch
