// The objective as the project states it (docs/method.md#objective): Eq. 9
// as a preset, the equal-service preset that counts the pack's deficit,
// fixed references and higher-is-better terms; and the premise check
// (docs/method.md#premise).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/model/ProjectSchema.h"
#include "core/study/Objective.h"
#include "core/study/PremiseCheck.h"
#include "core/study/ScenarioQuantities.h"

namespace tmsarch {
namespace {

Project winterProject() {
  Project p;
  Scenario s;
  s.name = "dyn";
  s.kind = Scenario::Kind::Dynamic;
  s.duration_s = 1800;
  p.scenarios = {s};
  return p;
}

ScenarioResult run(double energy, std::optional<double> tHeat, double packDeficit, bool packReached) {
  ScenarioResult r;
  r.scenario = "dyn";
  r.kind = Scenario::Kind::Dynamic;
  r.ok = true;
  r.energy_kWh = energy;
  r.tHeat_s = tHeat;
  r.compressorEnergy_kWh = 1;
  r.meanCop = 2;
  r.service.battery.applies = true;
  r.service.battery.deficit_Kh = packDeficit;
  if (packReached) r.service.battery.reachTime_s = 600;
  r.service.battery.finalDistance_K = packReached ? 0 : 3;
  r.service.cabin.applies = true;
  if (tHeat) r.service.cabin.reachTime_s = *tHeat;
  return r;
}

std::vector<std::optional<double>> objectives(const Project& p, ObjectiveDefinition& d,
                                              const std::vector<ScenarioResult>& runs) {
  std::vector<std::optional<ObjectiveTerms>> terms;
  for (const ScenarioResult& r : runs) terms.push_back(objectiveTerms(p, d, {r}));
  return performanceObjectives(terms, d);
}

TEST(ObjectiveTerms, Eq9PresetIsTheEnergyAndTimeToComfortNormalisedByTheirMaxima) {
  const Project p = winterProject();
  ObjectiveDefinition d = objectiveDefinition(p, paperEq9Objective());
  // A: 2 kWh, 300 s; B: 4 kWh, comfort not reached (counts 1800 s).
  const auto j = objectives(p, d, {run(2, 300.0, 0.1, false), run(4, std::nullopt, 0.4, false)});
  EXPECT_DOUBLE_EQ(*j[0], 2.0 / 4 + 300.0 / 1800);
  EXPECT_DOUBLE_EQ(*j[1], 2.0);
  EXPECT_EQ(d.references, (std::vector<double>{4, 1800}));
}

TEST(ObjectiveTerms, EqualServiceAlsoCountsThePacksDeficit) {
  const Project p = winterProject();
  ObjectiveDefinition d = objectiveDefinition(p, equalServiceObjective());
  // A saves energy and time by leaving the pack cold (0.4 K·h short), B
  // spends more on both and keeps the pack near its target (0.1 K·h).
  const auto j = objectives(p, d, {run(2, 300.0, 0.4, false), run(2.2, 330.0, 0.1, true)});
  EXPECT_DOUBLE_EQ(*j[0], 2.0 / 2.2 + 300.0 / 330 + 1.0);
  EXPECT_DOUBLE_EQ(*j[1], 1.0 + 1.0 + 0.1 / 0.4);
  EXPECT_LT(*j[1], *j[0]);
  ObjectiveDefinition paper = objectiveDefinition(p, paperEq9Objective());
  const auto k = objectives(p, paper, {run(2, 300.0, 0.4, false), run(2.2, 330.0, 0.1, true)});
  EXPECT_LT(*k[0], *k[1]);  // Eq. 9 prefers the cold pack
}

TEST(ObjectiveTerms, AFixedReferenceAndAHigherIsBetterTerm) {
  const Project p = winterProject();
  ObjectiveSpec spec;
  spec.terms = {{"energy_kWh", 2, 5.0}, {"mean_cop", 1, 4.0}};
  ObjectiveDefinition d = objectiveDefinition(p, spec);
  const auto j = objectives(p, d, {run(2, 300.0, 0, true)});
  // 2 x 2/5 - 1 x 2/4: the COP is better higher, so it is subtracted.
  EXPECT_DOUBLE_EQ(*j[0], 2 * 2.0 / 5 - 2.0 / 4);
  EXPECT_EQ(d.references, (std::vector<double>{5, 4}));
}

TEST(ObjectiveTerms, TheObjectivesOwnScenariosAreRead) {
  Project p = winterProject();
  Scenario fixed;
  fixed.name = "cold";
  p.scenarios.push_back(fixed);
  ObjectiveSpec spec = paperEq9Objective();
  spec.scenarios = {"cold"};
  EXPECT_EQ(objectiveScenarios(p, spec), std::vector<std::string>{"cold"});
  p.objective = spec;
  EXPECT_EQ(objectiveScenarios(p), std::vector<std::string>{"cold"});
}

TEST(ObjectiveTerms, TheTermKeysOfTheModelAreTheFixedDirectionQuantities) {
  const std::vector<std::string_view> keys = objectiveTermKeys();
  const std::vector<std::string_view> schemaKeys(std::begin(schema::kObjectiveMetricKeys),
                                                 std::end(schema::kObjectiveMetricKeys));
  EXPECT_EQ(keys, schemaKeys);
  for (std::string_view key : keys) {
    const ScenarioQuantity* q = findScenarioQuantity(key);
    ASSERT_TRUE(q);
    EXPECT_NE(q->sense(Project{}, Scenario{}), MetricSense::Describe) << key;
  }
}

TEST(ScenarioQuantities, APackTemperatureIsBetterWarmerWhenTheModeHeatsIt) {
  Project p;
  Mode heat, cool, neutral;
  heat.number = 1;
  heat.conditions.batteryAction = ThermalAction::HeatActive;
  cool.number = 9;
  cool.conditions.batteryAction = ThermalAction::CoolActive;
  cool.conditions.cabin = CabinNeed::Cool;
  neutral.number = 5;
  neutral.conditions.batteryAction = ThermalAction::Neutral;
  p.modes = {heat, cool, neutral};
  Scenario s;
  s.kind = Scenario::Kind::Fixed;
  const ScenarioQuantity* rise = findScenarioQuantity("battery_rise");
  const ScenarioQuantity* change = findScenarioQuantity("delta_T_battery");
  const ScenarioQuantity* cabin = findScenarioQuantity("delta_T_cabin");
  ASSERT_TRUE(rise && change && cabin);
  s.mode = 1;
  EXPECT_EQ(rise->sense(p, s), MetricSense::Maximise);
  EXPECT_EQ(change->sense(p, s), MetricSense::Maximise);
  EXPECT_EQ(cabin->sense(p, s), MetricSense::Maximise);
  s.mode = 9;
  EXPECT_EQ(change->sense(p, s), MetricSense::Minimise);
  EXPECT_EQ(cabin->sense(p, s), MetricSense::Minimise);
  s.mode = 5;
  EXPECT_EQ(change->sense(p, s), MetricSense::Describe);
  s.kind = Scenario::Kind::Dynamic;  // the purpose changes with the modes
  EXPECT_EQ(change->sense(p, s), MetricSense::Describe);
  // The deficit is lower-is-better in every scenario.
  EXPECT_EQ(findScenarioQuantity("battery_deficit_Kh")->sense(p, s), MetricSense::Minimise);
  // No study metric calls a summed pack rise lower-is-better.
  EXPECT_EQ(metricSense(StudyMetric::WeightedBatteryRise), MetricSense::Describe);
  EXPECT_EQ(metricSense(StudyMetric::WeightedBatteryDeficit), MetricSense::Minimise);
}

TEST(PremiseCheck, AMissedTargetTheObjectiveDoesNotCountIsSaidWithItsNumbers) {
  const Project p = winterProject();
  StudyResult study;
  study.objective = objectiveDefinition(p, paperEq9Objective());
  for (int i = 0; i < 3; ++i) {
    ArchitectureResult a;
    a.arch.id = "arch-" + std::to_string(i);
    a.verified = true;
    a.objective = 1.0;
    a.scenarios = {run(2, 300.0, 0.1 * (i + 1), i == 0)};
    a.scenarios[0].service.battery.finalDistance_K = i == 0 ? 0 : 2.5 + i;
    study.architectures.push_back(a);
  }
  ArchitectureResult unranked;  // no objective: not compared
  unranked.scenarios = {run(2, 300.0, 9, false)};
  study.architectures.push_back(unranked);
  const PremiseCheck premise = checkPremise(p, study);
  ASSERT_EQ(premise.targets.size(), 2u);  // cabin and pack; no drivetrain target
  const TargetTally& pack = premise.targets[1];
  EXPECT_EQ(pack.component, ServiceComponent::Battery);
  EXPECT_EQ(pack.met, 1);
  EXPECT_EQ(pack.compared, 3);
  EXPECT_FALSE(pack.counted);
  EXPECT_DOUBLE_EQ(pack.worstFinalDistance_K, 4.5);
  EXPECT_DOUBLE_EQ(pack.worstDeficit_Kh, 0.3);
  EXPECT_TRUE(premise.targets[0].counted);  // t_heat counts the cabin
  ASSERT_EQ(premise.warnings.size(), 1u);
  EXPECT_EQ(
      premise.warnings[0],
      "in dyn the pack ends outside its target in 2 of 3 architectures (up to 4.5 K from it at the end, up to 0.300 "
      "K·h outside it), and the objective (paper-eq9: energy_kWh/max + t_heat_s/max) does not count it: an "
      "architecture can rank well by leaving the pack outside its target");
  EXPECT_EQ(tallyLine(pack), "dyn: pack in its target at the end in 1 of 3 (not counted by the objective)");
  // The equal-service objective counts it: no warning.
  study.objective = objectiveDefinition(p, equalServiceObjective());
  EXPECT_TRUE(checkPremise(p, study).holds());
}

// The formula the files, the banner and the report print says which terms
// are subtracted: a higher-is-better metric (mean COP) takes a minus, also
// as the first term; the lower-is-better ones a plus. Without the signs
// (core/model alone knows no direction) every term is added.
TEST(ObjectiveTerms, TheFormulaSubtractsAHigherIsBetterTerm) {
  ObjectiveSpec spec;
  spec.terms = {{"energy_kWh", 1, std::nullopt}, {"mean_cop", 2, 3.5}};
  EXPECT_EQ(signedObjectiveFormula(spec), "energy_kWh/max - 2 x mean_cop/3.5");
  EXPECT_EQ(objectiveFormula(spec), "energy_kWh/max + 2 x mean_cop/3.5");
  spec.terms = {{"mean_cop", 1, std::nullopt}, {"t_heat_s", 1, std::nullopt}};
  EXPECT_EQ(signedObjectiveFormula(spec), "-mean_cop/max + t_heat_s/max");
  EXPECT_EQ(signedObjectiveFormula(equalServiceObjective()), "energy_kWh/max + t_heat_s/max + battery_deficit_Kh/max");
}

}  // namespace
}  // namespace tmsarch
