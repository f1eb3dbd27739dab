// Every class of input error of docs/method.md#faults, each with its JSON pointer and the
// words a user sees; the default project edited in one place per test.

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/model/ProjectFile.h"
#include "tests/core/model/ProjectTestSupport.h"

namespace tmsarch {
namespace {

using testing::hasProblem;
using testing::ojson;
using testing::problemsAfter;
using testing::problemsOfText;

ojson edge(const char* from, const char* to) {
  return ojson{{"from", from}, {"to", to}};
}

TEST(ProjectValidation, DefaultProjectIsValid) {
  EXPECT_TRUE(validateProject(defaultProject()).empty()) << testing::describe(validateProject(defaultProject()));
}

// ---- heat transfers -------------------------------------------------------------

TEST(ProjectValidation, UnknownComponentIsReportedOnceWithASuggestion) {
  auto ds = problemsAfter([](ojson& d) { d["modes"][0]["edges"][0]["from"] = "LCX"; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/0/edges/0/from", "unknown component \"LCX\""));
  EXPECT_NE(ds[0].fix.find("did you mean \"LCC\""), std::string::npos) << ds[0].fix;
  EXPECT_EQ(ds[0].file, "p.json");
}

TEST(ProjectValidation, SelfLoop) {
  auto ds = problemsAfter([](ojson& d) { d["modes"][0]["edges"][0] = edge("LCC", "LCC"); });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/0/edges/0", "self-loop: heat transfer from LCC to itself"));
}

TEST(ProjectValidation, DuplicateEdge) {
  auto ds = problemsAfter([](ojson& d) { d["modes"][0]["edges"].push_back(edge("LCC", "CAB")); });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/0/edges/3", "duplicate heat transfer LCC -> CAB (also edge 0)"));
}

TEST(ProjectValidation, ReverseEdgeCountsAsDuplicate) {
  auto ds = problemsAfter([](ojson& d) { d["modes"][0]["edges"].push_back(edge("CAB", "LCC")); });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/0/edges/3", "CAB -> LCC is the reverse of edge 0 (LCC -> CAB)"));
}

TEST(ProjectValidation, EmptyMode) {
  auto ds = problemsAfter([](ojson& d) { d["modes"][4]["edges"] = ojson::array(); });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/4/edges", "mode 5 has no heat transfers"));
}

TEST(ProjectValidation, NoModesAtAll) {
  auto ds = problemsAfter([](ojson& d) {
    d["modes"] = ojson::array();
    d["scenarios"] = ojson::array();
  });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes", "the project has no operating modes"));
}

TEST(ProjectValidation, NoComponentsAtAll) {
  auto ds = problemsAfter([](ojson& d) { d["components"] = ojson::array(); });
  EXPECT_TRUE(hasProblem(ds, "/components", "the project has no components"));
}

// ---- driving pumps ----------------------------------------------------------------

TEST(ProjectValidation, GroupWithoutPumpedComponent) {
  // Mode 1 with RAD1 -> BAT instead of RAD1 -> CHL: {RAD1, BAT} has no pump.
  auto ds = problemsAfter([](ojson& d) { d["modes"][0]["edges"][2] = edge("RAD1", "BAT"); });
  // LCC -> BAT and RAD1 -> BAT now join one group {LCC, CAB, BAT, RAD1}, in
  // which the pumped LCC is not an end of RAD1 -> BAT.
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/0/edges",
                         "group {BAT, CAB, LCC, RAD1} has no pumped component that is an end of every one"));

  ds = problemsAfter([](ojson& d) { d["modes"][4]["edges"][1] = edge("RAD1", "BAT"); });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/4/edges", "mode 5: group {BAT, RAD1} has no pumped component"));
}

TEST(ProjectValidation, GroupWithoutCommonPumpedComponent) {
  // Mode 5 plus CAB -> CHL: one group, LCC on one edge, CHL on two of three.
  auto ds = problemsAfter([](ojson& d) { d["modes"][4]["edges"].push_back(edge("CAB", "CHL")); });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/4/edges", "has no pumped component that is an end of every one"));
}

TEST(ProjectValidation, RemovingAPumpBreaksEveryGroupItDrove) {
  auto ds = problemsAfter([](ojson& d) { d["components"][0].erase("pump"); });
  EXPECT_TRUE(hasProblem(ds, "/pump_priority/1", "component \"LCC\" has no pump"));
  // Mode 5 = {LCC, CAB}, {RAD1, CHL}.
  EXPECT_TRUE(hasProblem(ds, "/modes/4/edges", "mode 5: group {CAB, LCC} has no pumped component"));
}

// ---- contradictory modes ------------------------------------------------------------

TEST(ProjectValidation, IdenticalConditionsDifferentEdges) {
  auto ds = problemsAfter([](ojson& d) { d["modes"][1]["conditions"] = d["modes"][0]["conditions"]; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/1/conditions", "modes 1 and 2 contradict each other"));
}

TEST(ProjectValidation, OverlappingBandsContradict) {
  // Mode 5 (battery 15..25) widened to 15..30 overlaps mode 4 (25..40), both
  // with the drivetrain below 25 and ambient below 20.
  auto ds = problemsAfter([](ojson& d) { d["modes"][4]["conditions"]["battery_C"]["max"] = 30.0; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/4/conditions",
                         "modes 4 and 5 contradict each other: both apply at ambient below 20 degC, battery 25 to 30 "
                         "degC, drivetrain below 25 degC but ask"));
}

TEST(ProjectValidation, BandsThatOnlyTouchDoNotContradict) {
  // The default modes meet at 15, 25, 35 and 40 degC (inclusive bands).
  EXPECT_TRUE(validateProject(defaultProject()).empty());
}

TEST(ProjectValidation, RepeatedModeIsRedundant) {
  auto ds = problemsAfter([](ojson& d) {
    ojson copy = d["modes"][0];
    copy["number"] = 14;
    d["modes"].push_back(copy);
  });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/13", "mode 14 repeats mode 1"));
}

TEST(ProjectValidation, EmptyBand) {
  auto ds = problemsAfter([](ojson& d) {
    d["modes"][2]["conditions"]["battery_C"] = ojson{{"min", 40.0}, {"max", 25.0}};
  });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(
      hasProblem(ds, "/modes/2/conditions/battery_C", "mode 3: the battery_C band is empty (min 40 is above max 25)"));
}

TEST(ProjectValidation, SingleTemperatureBand) {
  auto ds = problemsAfter([](ojson& d) {
    d["modes"][2]["conditions"]["battery_C"] = ojson{{"min", 30.0}, {"max", 30.0}};
  });
  EXPECT_TRUE(hasProblem(ds, "/modes/2/conditions/battery_C", "band is the single temperature 30"));
}

TEST(ProjectValidation, BandBoundBelowAbsoluteZero) {
  auto ds = problemsAfter([](ojson& d) { d["modes"][0]["conditions"]["ambient_C"]["min"] = -300.0; });
  EXPECT_TRUE(hasProblem(ds, "/modes/0/conditions/ambient_C/min", "\"min\" = -300 is out of range"));
}

TEST(ProjectValidation, CabinNeedContradictsCabinAction) {
  auto ds = problemsAfter([](ojson& d) { d["modes"][0]["conditions"]["cabin_action"] = "cool-active"; });
  EXPECT_TRUE(hasProblem(ds, "/modes/0/conditions/cabin_action",
                         "mode 1: cabin need \"heat\" contradicts cabin_action \"cool-active\""));
}

TEST(ProjectValidation, ActionContradictsTheDirectionOfHeat) {
  // Mode 1 heats the battery (LCC -> BAT); calling it cooling is a mistake.
  auto ds = problemsAfter([](ojson& d) { d["modes"][0]["conditions"]["battery_action"] = "cool-passive"; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/0/conditions/battery_action",
                         "battery_action is \"cool-passive\" but BAT only receives heat in this mode"));
}

TEST(ProjectValidation, ActionOnADeviceThatTakesNoPart) {
  // Mode 5 leaves the battery idle; "heat-active" would need a heat transfer.
  auto ds = problemsAfter([](ojson& d) { d["modes"][4]["conditions"]["battery_action"] = "heat-active"; });
  EXPECT_TRUE(
      hasProblem(ds, "/modes/4/conditions/battery_action", "but no battery component takes part in a heat transfer"));
}

TEST(ProjectValidation, ChargingSeasonWhileDriving) {
  auto ds = problemsAfter([](ojson& d) { d["modes"][6]["conditions"]["vehicle"] = "driving"; });
  EXPECT_TRUE(
      hasProblem(ds, "/modes/6/conditions/vehicle", "a charging-season mode cannot apply while the vehicle drives"));
}

TEST(ProjectValidation, DuplicateModeNumber) {
  auto ds = problemsAfter([](ojson& d) { d["modes"][1]["number"] = 1; });
  EXPECT_TRUE(hasProblem(ds, "/modes/1/number", "duplicate mode number 1 (also /modes/0)"));
  // Mode 2 is gone, so its fixed test holds an undefined mode.
  EXPECT_TRUE(hasProblem(ds, "/scenarios/1/mode", "holds mode 2, which the project does not define"));
}

// ---- physical parameters ------------------------------------------------------------

TEST(ProjectValidation, NegativeParameter) {
  auto ds = problemsAfter([](ojson& d) { d["components"][3]["params"]["capacity_kWh"] = -5.0; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/components/3/params/capacity_kWh", "\"capacity_kWh\" = -5 is negative"));
  EXPECT_EQ(ds[0].fix, "use a value between 0.001 and 10000");
}

// Bounds by what the hydraulic model can run (issue: a head of 0.001 kPa
// validated and then starved every architecture).
TEST(ProjectValidation, PumpHeadTooWeakToDriveTheVerifiedFlow) {
  auto ds = problemsAfter([](ojson& d) { d["components"][0]["pump"]["head_kPa"] = 0.001; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/components/0/pump/head_kPa", "\"head_kPa\" = 0.001 is out of range"));
  EXPECT_EQ(ds[0].fix,
            "use a value between 1 and 10000: a weaker pump cannot drive the 0.1 L/min that verification needs "
            "through every component of its group");
  EXPECT_TRUE(problemsAfter([](ojson& d) { d["components"][0]["pump"]["head_kPa"] = 1.0; }).empty());
}

TEST(ProjectValidation, PumpShutOffFlowTooSmallToDriveTheVerifiedFlow) {
  auto ds = problemsAfter([](ojson& d) { d["components"][1]["pump"]["max_flow_Lpm"] = 0.5; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/components/1/pump/max_flow_Lpm", "\"max_flow_Lpm\" = 0.5 is out of range"));
  EXPECT_EQ(ds[0].fix.rfind("use a value between 5 and 10000: a weaker pump", 0), 0u) << ds[0].fix;
}

// BAT's 20 kPa at a nominal 0.001 L/min is 20 * (0.1 / 0.001)^2 = 200000 kPa
// at the 0.1 L/min verification needs: no pump (60 kPa at most) can do it.
TEST(ProjectValidation, ComponentTooResistiveForEveryPump) {
  auto ds = problemsAfter([](ojson& d) { d["components"][3]["params"]["flow_nominal_Lpm"] = 0.001; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/components/3/params",
                         "component \"BAT\" drops 200000 kPa at 0.1 L/min (dp_nominal_kPa 20 at flow_nominal_Lpm "
                         "0.001), more than the strongest pump's head of 60 kPa"));
  EXPECT_EQ(ds[0].fix.rfind("give it a lower dp_nominal_kPa or a higher flow_nominal_Lpm", 0), 0u) << ds[0].fix;
  // An out-of-range value is reported by itself, not again as a resistance.
  ds = problemsAfter([](ojson& d) { d["components"][3]["params"]["flow_nominal_Lpm"] = 1e-6; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/components/3/params/flow_nominal_Lpm", "out of range"));
}

TEST(ProjectValidation, OutOfRangeParameter) {
  auto ds = problemsAfter([](ojson& d) { d["components"][2]["params"]["fresh_air_share"] = 1.5; });
  EXPECT_TRUE(hasProblem(ds, "/components/2/params/fresh_air_share", "\"fresh_air_share\" = 1.5 is out of range"));
}

TEST(ProjectValidation, NaNWrittenAsStringIsNotANumber) {
  auto ds = problemsAfter([](ojson& d) { d["components"][3]["params"]["r25_mOhm"] = "NaN"; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/components/3/params/r25_mOhm", "\"r25_mOhm\" must be a number, not string"));
  EXPECT_NE(ds[0].fix.find("JSON has no NaN"), std::string::npos);
}

TEST(ProjectValidation, NaNAndInfinityInMemory) {
  Project p = defaultProject();
  p.components[3].params["r25_mOhm"] = std::numeric_limits<double>::quiet_NaN();
  p.parameters.vehicle.mass_kg = std::numeric_limits<double>::infinity();
  p.scenarios[0].ambient_C = -std::numeric_limits<double>::quiet_NaN();
  auto ds = validateProject(p, "edit");
  ASSERT_EQ(ds.size(), 3u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/components/3/params/r25_mOhm", "\"r25_mOhm\" is NaN (not a number)"));
  EXPECT_TRUE(hasProblem(ds, "/parameters/vehicle/mass_kg", "\"mass_kg\" is infinite"));
  EXPECT_TRUE(hasProblem(ds, "/scenarios/0/ambient_C", "\"ambient_C\" is NaN"));
  EXPECT_EQ(ds[0].file, "edit");
}

TEST(ProjectValidation, PumpParameters) {
  auto ds = problemsAfter([](ojson& d) { d["components"][0]["pump"]["efficiency"] = 1.2; });
  EXPECT_TRUE(hasProblem(ds, "/components/0/pump/efficiency", "\"efficiency\" = 1.2 is out of range"));
}

TEST(ProjectValidation, GlobalParameters) {
  auto ds = problemsAfter([](ojson& d) {
    d["parameters"]["coolant"]["cp_J_per_kgK"] = 0.0;
    d["parameters"]["lines"]["cells"] = 0;
  });
  EXPECT_TRUE(hasProblem(ds, "/parameters/coolant/cp_J_per_kgK", "\"cp_J_per_kgK\" = 0 is out of range"));
  EXPECT_TRUE(hasProblem(ds, "/parameters/lines/cells", "\"cells\" = 0 is out of range"));
}

TEST(ProjectValidation, DrivetrainLossSharesMustAddUp) {
  auto ds = problemsAfter([](ojson& d) { d["components"][4]["params"]["motor_loss_share"] = 0.6; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/components/4/params", "the drivetrain's loss shares add up to 0.9, not 1"));
}

TEST(ProjectValidation, RadiatorNeedsAir) {
  auto ds = problemsAfter([](ojson& d) {
    d["components"][5]["params"]["fan_air_kg_per_s"] = 0.0;
    d["components"][5]["params"]["ram_area_m2"] = 0.0;
  });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/components/5/params", "the radiator gets no air"));
}

TEST(ProjectValidation, HugeNumberIsLocated) {
  std::string text = testing::defaultProjectDocument().dump(2);
  const std::string from = "\"mass_kg\": 3084.0";
  auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "\"mass_kg\": 1e999");
  auto ds = problemsOfText(text);
  ASSERT_EQ(ds.size(), 1u);
  std::size_t line = 1 + std::count(text.begin(), text.begin() + at, '\n');
  EXPECT_EQ(ds[0].where.rfind("line " + std::to_string(line) + ", column ", 0), 0u) << ds[0].where;
  EXPECT_NE(ds[0].message.find("number overflow parsing '1e999'"), std::string::npos) << ds[0].message;
}

TEST(ProjectValidation, ScenarioTemperatures) {
  auto ds = problemsAfter([](ojson& d) {
    d["scenarios"][0]["ambient_C"] = 85.0;
    d["scenarios"][12]["cabin_setpoint_C"] = -5.0;
    d["scenarios"][1]["duration_s"] = 0.0;
  });
  ASSERT_EQ(ds.size(), 3u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/scenarios/0/ambient_C", "\"ambient_C\" = 85 is out of range"));
  EXPECT_TRUE(hasProblem(ds, "/scenarios/12/cabin_setpoint_C", "\"cabin_setpoint_C\" = -5 is negative"));
  EXPECT_TRUE(hasProblem(ds, "/scenarios/1/duration_s", "\"duration_s\" = 0 is out of range"));
}

// ---- file structure -----------------------------------------------------------------

TEST(ProjectValidation, UnknownKeySuggestsTheKnownOne) {
  auto ds = problemsAfter([](ojson& d) {
    d["modes"][0]["edgse"] = d["modes"][0]["edges"];
    d["modes"][0].erase("edges");
  });
  ASSERT_EQ(ds.size(), 2u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/0/edgse", "unknown key \"edgse\""));
  EXPECT_EQ(ds[0].fix, "did you mean \"edges\"?");
  EXPECT_TRUE(hasProblem(ds, "/modes/0/edges", "missing \"edges\""));
}

TEST(ProjectValidation, WrongTypes) {
  auto ds = problemsAfter([](ojson& d) {
    d["modes"][0]["number"] = "1";
    d["modes"][1]["number"] = 2.5;
    d["components"][0]["id"] = 7;
    d["study"]["exhaustive"] = "no";
    d["modes"][2]["conditions"]["battery_C"] = 25.0;
  });
  EXPECT_TRUE(hasProblem(ds, "/modes/0/number", "\"number\" must be a whole number, not string"));
  EXPECT_TRUE(hasProblem(ds, "/modes/1/number", "\"number\" = 2.5 is not a whole number"));
  EXPECT_TRUE(hasProblem(ds, "/components/0/id", "\"id\" must be a string, not number"));
  EXPECT_TRUE(hasProblem(ds, "/study/exhaustive", "\"exhaustive\" must be true or false, not string"));
  EXPECT_TRUE(hasProblem(ds, "/modes/2/conditions/battery_C", "expected an object {\"min\": ..., \"max\": ...}"));
}

TEST(ProjectValidation, UnknownEnumerationValue) {
  auto ds = problemsAfter([](ojson& d) { d["modes"][0]["conditions"]["season"] = "wintr"; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/0/conditions/season", "unknown value \"wintr\""));
  EXPECT_NE(ds[0].fix.find("did you mean \"winter\"?"), std::string::npos);
}

TEST(ProjectValidation, ElementOfWrongTypeKeepsLaterIndices) {
  // A broken component must not shift the pointers of the components after it.
  auto ds = problemsAfter([](ojson& d) {
    d["components"].insert(d["components"].begin(), ojson(5));
    d["components"][4]["params"]["capacity_kWh"] = -1.0;  // BAT, now at index 4
  });
  EXPECT_TRUE(hasProblem(ds, "/components/0", "expected a component object, not number"));
  EXPECT_TRUE(hasProblem(ds, "/components/4/params/capacity_kWh", "is negative"));
  EXPECT_FALSE(hasProblem(ds, "/components/0/id", "empty component id"));
}

TEST(ProjectValidation, WrongFormat) {
  auto ds = problemsAfter([](ojson& d) { d["format"] = "tmsarch-architecture/1"; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/format", "not a tmsarch project (format \"tmsarch-architecture/1\")"));
}

TEST(ProjectValidation, MissingFormat) {
  auto ds = problemsAfter([](ojson& d) { d.erase("format"); });
  EXPECT_TRUE(hasProblem(ds, "/format", "missing \"format\""));
}

TEST(ProjectValidation, NewerSchemaVersion) {
  auto ds = problemsAfter([](ojson& d) { d["schema_version"] = 4; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/schema_version", "schema version 4 is not supported"));
  EXPECT_NE(ds[0].message.find("written by a newer tmsarch"), std::string::npos);
  EXPECT_NE(ds[0].fix.find("reads schema versions 1 to 3"), std::string::npos);
}

TEST(ProjectValidation, NotAnObject) {
  auto ds = problemsOfText("[1, 2]");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_TRUE(hasProblem(ds, "/", "a project file is a JSON object, not array"));
}

// ---- ids and names ------------------------------------------------------------------

TEST(ProjectValidation, DuplicateComponentIdAndName) {
  auto ds = problemsAfter([](ojson& d) {
    d["components"][6]["id"] = "RAD1";
    d["components"][6]["name"] = "radiator 1";
    d["pump_priority"][2] = "RAD1";
    for (auto& m : d["modes"])
      for (auto& e : m["edges"]) {
        if (e["from"] == "RAD2") e["from"] = "RAD1";
        if (e["to"] == "RAD2") e["to"] = "RAD1";
      }
  });
  EXPECT_TRUE(hasProblem(ds, "/components/6/id", "duplicate component id \"RAD1\" (also /components/5)"));
  EXPECT_TRUE(hasProblem(ds, "/components/6/name", "duplicate component name \"radiator 1\" (also /components/5)"));
}

TEST(ProjectValidation, ComponentIdsMustBePlainAndNotLookLikeJunctions) {
  auto ds = problemsAfter([](ojson& d) {
    d["components"].push_back(ojson{{"id", "J12"}, {"kind", "heater"}});
    d["components"].push_back(ojson{{"id", "PTC heater"}, {"kind", "heater"}});
    d["components"].push_back(ojson{{"id", ""}, {"kind", "heater"}});
  });
  ASSERT_EQ(ds.size(), 3u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/components/7/id", "component id \"J12\" is reserved for junctions"));
  EXPECT_TRUE(hasProblem(ds, "/components/8/id", "contains characters other than letters, digits"));
  EXPECT_TRUE(hasProblem(ds, "/components/9/id", "empty component id"));
}

TEST(ProjectValidation, UnknownKindAndItsParameters) {
  auto ds = problemsAfter([](ojson& d) {
    d["components"].push_back(ojson{{"id", "INV"}, {"kind", "inverter"}, {"params", {{"heat_W", 300.0}}}});
  });
  // The parameters of an unknown kind cannot be judged: one problem, not two.
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/components/7/kind", "unknown component kind \"inverter\""));
}

TEST(ProjectValidation, ParameterTheKindDoesNotHave) {
  auto ds = problemsAfter([](ojson& d) { d["components"][3]["params"]["capacity_kwh"] = 100.0; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/components/3/params/capacity_kwh", "a battery has no parameter \"capacity_kwh\""));
  EXPECT_NE(ds[0].fix.find("did you mean \"capacity_kWh\"?"), std::string::npos);
}

TEST(ProjectValidation, DuplicateScenarioName) {
  auto ds = problemsAfter([](ojson& d) { d["scenarios"][1]["name"] = "fixed-mode-1"; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/scenarios/1/name", "duplicate scenario name \"fixed-mode-1\" (also /scenarios/0)"));
}

TEST(ProjectValidation, FixedScenarioOfAnUndefinedMode) {
  auto ds = problemsAfter([](ojson& d) { d["scenarios"][0]["mode"] = 99; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/scenarios/0/mode",
                         "scenario \"fixed-mode-1\" holds mode 99, which the project does not define"));
}

TEST(ProjectValidation, DynamicScenarioWithAMode) {
  auto ds = problemsAfter([](ojson& d) { d["scenarios"][12]["mode"] = 1; });
  EXPECT_TRUE(hasProblem(ds, "/scenarios/12/mode", "a dynamic scenario picks its modes itself"));
}

TEST(ProjectValidation, PumpPriorityProblems) {
  auto ds = problemsAfter([](ojson& d) { d["pump_priority"] = ojson{"CHL", "XYZ", "CAB", "CHL", 3}; });
  ASSERT_EQ(ds.size(), 4u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/pump_priority/1", "unknown component \"XYZ\""));
  EXPECT_TRUE(hasProblem(ds, "/pump_priority/2", "component \"CAB\" has no pump"));
  EXPECT_TRUE(hasProblem(ds, "/pump_priority/3", "\"CHL\" is listed twice (also /pump_priority/0)"));
  EXPECT_TRUE(hasProblem(ds, "/pump_priority/4", "expected a component id, not number"));
}

TEST(ProjectValidation, StudySettings) {
  auto ds = problemsAfter([](ojson& d) {
    d["study"]["sequences"] = 0;
    d["study"]["threads"] = -1;
    d["study"]["seed"] = -3;
    d["study"]["policy"] = "best";
  });
  ASSERT_EQ(ds.size(), 4u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/study/sequences", "\"sequences\" = 0 is out of range"));
  EXPECT_TRUE(hasProblem(ds, "/study/threads", "\"threads\" = -1 is out of range"));
  EXPECT_TRUE(hasProblem(ds, "/study/seed", "\"seed\" = -3 is negative"));
  EXPECT_TRUE(hasProblem(ds, "/study/policy", "unknown value \"best\""));
}

TEST(ProjectValidation, ScreenIsACountOfArchitecturesOrZero) {
  auto ds = problemsAfter([](ojson& d) { d["study"]["screen"] = -2; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/study/screen", "\"screen\" = -2 is out of range"));
  EXPECT_NE(ds[0].fix.find("or 0 for no screening"), std::string::npos) << ds[0].fix;
  EXPECT_TRUE(problemsAfter([](ojson& d) { d["study"]["screen"] = 0; }).empty());
  EXPECT_TRUE(problemsAfter([](ojson& d) { d["study"]["screen"] = 300; }).empty());
}

// ---- uncertainty (docs/method.md#robust-front) -----------------------------------

TEST(ProjectValidation, NegativeSpreadIsNamedWithItsPlace) {
  auto ds = problemsAfter([](ojson& d) { d["uncertainty"] = {{"samples", 10}, {"spreads", {{"ua", -0.1}}}}; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/uncertainty/spreads/ua", "the spread \"ua\" = -0.1 is negative"));
  EXPECT_NE(ds[0].fix.find("at least 0 and below 1"), std::string::npos) << ds[0].fix;
  EXPECT_EQ(ds[0].file, "p.json");
}

TEST(ProjectValidation, SpreadOfOneOrMoreCouldMakeAParameterZero) {
  auto ds = problemsAfter([](ojson& d) {
    d["uncertainty"] = {{"spreads", {{"pump_head", 1.0}, {"heat_pump_efficiency", 2.5}}}};
  });
  ASSERT_EQ(ds.size(), 2u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/uncertainty/spreads/pump_head", "the spread \"pump_head\" = 1 is 1 or more"));
  EXPECT_TRUE(hasProblem(ds, "/uncertainty/spreads/heat_pump_efficiency", "= 2.5 is 1 or more"));
  EXPECT_TRUE(problemsAfter([](ojson& d) { d["uncertainty"] = {{"spreads", {{"mass", 0.99}}}}; }).empty());
  EXPECT_TRUE(problemsAfter([](ojson& d) { d["uncertainty"] = {{"spreads", {{"mass", 0}}}}; }).empty());
}

TEST(ProjectValidation, UnknownSpreadKeyIsRefusedWithASuggestion) {
  auto ds = problemsAfter([](ojson& d) { d["uncertainty"] = {{"spreads", {{"pump_heads", 0.1}}}}; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/uncertainty/spreads/pump_heads", "unknown key \"pump_heads\""));
  EXPECT_NE(ds[0].fix.find("pump_head"), std::string::npos) << ds[0].fix;
  auto top = problemsAfter([](ojson& d) { d["uncertainty"] = {{"sample", 10}}; });
  ASSERT_EQ(top.size(), 1u) << testing::describe(top);
  EXPECT_TRUE(hasProblem(top, "/uncertainty/sample", "unknown key \"sample\""));
}

TEST(ProjectValidation, UncertaintySamplesAreACountOrZero) {
  auto ds = problemsAfter([](ojson& d) { d["uncertainty"] = {{"samples", -1}}; });
  ASSERT_EQ(ds.size(), 1u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/uncertainty/samples", "\"samples\" = -1 is out of range"));
  EXPECT_NE(ds[0].fix.find("or 0 for none"), std::string::npos) << ds[0].fix;
  auto beyond = problemsAfter([](ojson& d) { d["uncertainty"] = {{"samples", 100001}}; });
  EXPECT_TRUE(hasProblem(beyond, "/uncertainty/samples", "is out of range"));
  auto seed = problemsAfter([](ojson& d) { d["uncertainty"] = {{"seed", -4}}; });
  ASSERT_EQ(seed.size(), 1u) << testing::describe(seed);
  EXPECT_EQ(seed[0].where, "/uncertainty/seed");
  auto shape = problemsAfter([](ojson& d) { d["uncertainty"] = {{"spreads", 0.1}}; });
  ASSERT_EQ(shape.size(), 1u) << testing::describe(shape);
  EXPECT_EQ(shape[0].where, "/uncertainty/spreads");
  EXPECT_TRUE(problemsAfter([](ojson& d) { d["uncertainty"] = {{"samples", 50}, {"seed", 9}}; }).empty());
}

TEST(ProjectValidation, ManyModesStayLinearInProblems) {
  // 3000 modes that all overlap: each is reported once against one partner.
  Project p = defaultProject();
  p.scenarios.clear();
  const int lcc = p.componentIndex("LCC"), cab = p.componentIndex("CAB"), bat = p.componentIndex("BAT");
  p.tuning = {};  // its pumps drive the default modes' groups, not these
  p.modes.assign(3000, Mode(p.modes[0]));
  for (std::size_t m = 0; m < p.modes.size(); ++m) {
    p.modes[m].number = int(m) + 1;
    p.modes[m].edges = {{lcc, cab}, {lcc, bat}};
    if (m % 2) p.modes[m].edges.pop_back();
    p.modes[m].conditions.batteryAction = m % 2 ? ThermalAction::Neutral : ThermalAction::HeatActive;
  }
  auto ds = validateProject(p);
  ASSERT_EQ(ds.size(), 2999u);
  EXPECT_TRUE(hasProblem(ds, "/modes/1/conditions", "modes 1 and 2 contradict each other"));
  EXPECT_TRUE(hasProblem(ds, "/modes/2", "mode 3 repeats mode 1"));
}

// ---- several at once ------------------------------------------------------------------

TEST(ProjectValidation, SeveralProblemsAreReportedTogether) {
  auto ds = problemsAfter([](ojson& d) {
    d["colour"] = "red";
    d["components"][3]["params"]["r25_mOhm"] = -1.0;
    d["modes"][0]["edges"][2] = edge("RAD1", "RAD1");
    d["scenarios"][0]["mode"] = 42;
    d["parameters"]["vehicle"]["mass_kg"] = "heavy";
  });
  ASSERT_EQ(ds.size(), 5u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/colour", "unknown key \"colour\""));
  EXPECT_TRUE(hasProblem(ds, "/components/3/params/r25_mOhm", "is negative"));
  EXPECT_TRUE(hasProblem(ds, "/modes/0/edges/2", "self-loop"));
  EXPECT_TRUE(hasProblem(ds, "/scenarios/0/mode", "holds mode 42"));
  EXPECT_TRUE(hasProblem(ds, "/parameters/vehicle/mass_kg", "must be a number, not string"));
  for (const auto& d : ds) {
    EXPECT_EQ(d.file, "p.json");
    EXPECT_FALSE(d.fix.empty()) << d.format();
  }
}

TEST(ProjectValidation, ReadProblemsSilenceTheirConsequences) {
  // An edge with an unknown end cannot be analysed: no group or contradiction
  // diagnostics may pile up on top of the one real problem.
  auto ds = problemsAfter([](ojson& d) {
    d["modes"][0]["edges"][1]["to"] = 17;
    d["modes"][1]["conditions"]["cabin"] = 3;
  });
  ASSERT_EQ(ds.size(), 2u) << testing::describe(ds);
  EXPECT_TRUE(hasProblem(ds, "/modes/0/edges/1/to", "\"to\" must be a string, not number"));
  EXPECT_TRUE(hasProblem(ds, "/modes/1/conditions/cabin", "\"cabin\" must be a string, not number"));
}

}  // namespace
}  // namespace tmsarch
