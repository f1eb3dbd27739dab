#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "core/enumerate/Enumerator.h"
#include "core/hydraulics/FlowCheckedValves.h"
#include "core/model/ProjectFile.h"
#include "core/valves/ValvePlacer.h"
#include "core/verify/Verifier.h"

namespace tmsarch {
namespace {

const std::string kProjects = std::string(TMSARCH_TEST_DATA_DIR) + "/flow-check/";

// A copy of component `of` named `id` that takes part in every heat transfer
// of `of` (a second pack wired like the first).
void addFollower(Project& p, const std::string& of, const std::string& id) {
  const int source = p.componentIndex(of);
  Component c = p.components.at(source);
  c.id = id;
  c.name = "follower of " + of;
  p.components.push_back(c);
  const int copy = static_cast<int>(p.components.size()) - 1;
  for (Mode& m : p.modes) {
    std::vector<HeatTransfer> extra;
    for (const HeatTransfer& e : m.edges)
      if (e.from == source || e.to == source)
        extra.push_back({e.from == source ? copy : e.from, e.to == source ? copy : e.to});
    m.edges.insert(m.edges.end(), extra.begin(), extra.end());
  }
}

struct Outcome {
  int architectures = 0;
  int starvedUnderMinimum = 0;  // minimum valve set fails the hydraulic check
  int repaired = 0;             // the flow check added valves and verification passes
  int rejected = 0;             // FlowStarvationError
  int extraValves = 0;          // valves added over the minimum, summed
  std::string failures;         // architectures that fail verification after the flow check
};

// Enumerates with the project's study settings and `sequences`, places the
// minimum valves and the flow-checked valves on each architecture and
// verifies both (docs/method.md#valve-placement, flow check).
Outcome run(const Project& project, int sequences) {
  EnumerationOptions options = enumerationOptions(project.study);
  options.sequences = sequences;
  const EnumerationResult result = enumerateArchitectures(project, options);
  Outcome out;
  for (const Architecture& found : result.architectures) {
    ++out.architectures;
    Architecture minimum = found, checked = found;
    placeValves(project, minimum);
    const bool minimumOk = verifyArchitecture(project, minimum).ok();
    out.starvedUnderMinimum += !minimumOk;
    EXPECT_EQ(minimumOk, starvedComponents(project, minimum).empty()) << found.id;
    try {
      placeValvesWithFlowCheck(project, checked);
    } catch (const FlowStarvationError&) {
      ++out.rejected;
      continue;
    }
    const VerificationReport report = verifyArchitecture(project, checked);
    for (const auto& issue : report.issues)
      out.failures += found.id + " mode " + std::to_string(issue.mode) + ": " + issue.reason + "\n";
    if (minimumOk) {
      // Nothing starves: the minimum is kept exactly.
      EXPECT_EQ(checked.lines, minimum.lines) << found.id;
      EXPECT_EQ(checked.modes, minimum.modes) << found.id;
      EXPECT_EQ(checked.complexity, minimum.complexity) << found.id;
    } else {
      out.repaired += report.ok();
      out.extraValves += checked.complexity.valves - minimum.complexity.valves;
      EXPECT_GT(checked.complexity.valves, minimum.complexity.valves) << found.id;
      EXPECT_EQ(checked.complexity.factor - minimum.complexity.factor,
                checked.complexity.valves - minimum.complexity.valves)
          << found.id << ": the added valves count in the complexity factor";
    }
  }
  std::cout << out.architectures << " architectures, " << out.starvedUnderMinimum
            << " starved under the minimum valve set, " << out.repaired << " repaired (+" << out.extraValves
            << " valves), " << out.rejected << " rejected\n";
  return out;
}

// The reported case: with a second pack BAT2 wired like BAT, one of the 30
// architectures (seed 1) leaves DT of mode 3's group {BAT,DT,RAD2,BAT2}
// starved under the minimum valve set (-0.0536 L/min); the flow check adds
// the valve that restores it.
TEST(FlowCheckedPlacement, TwoBatteryPacksTheStarvedArchitectureGetsAValveAndVerifies) {
  const Project project = loadProject(kProjects + "two-battery-packs.json");
  const Outcome o = run(project, 30);
  EXPECT_EQ(o.architectures, 30);
  EXPECT_EQ(o.starvedUnderMinimum, 1);
  EXPECT_EQ(o.repaired, 1);
  EXPECT_EQ(o.rejected, 0);
  EXPECT_EQ(o.extraValves, 1);
  EXPECT_EQ(o.failures, "");
}

// More components: a third pack. Five of 100 architectures starve a pack in
// modes 1, 2, 7 or 11 under the minimum; one added valve repairs each.
TEST(FlowCheckedPlacement, ThreeBatteryPacksEveryStarvedArchitectureIsRepairedOrRejected) {
  Project project = loadProject(kProjects + "two-battery-packs.json");
  addFollower(project, "BAT", "BAT3");
  const Outcome o = run(project, 100);
  EXPECT_EQ(o.architectures, 100);
  EXPECT_EQ(o.starvedUnderMinimum, 5);
  EXPECT_EQ(o.repaired, 5);
  EXPECT_EQ(o.rejected, 0);
  EXPECT_EQ(o.extraValves, 5);
  EXPECT_EQ(o.failures, "");
}

// Fewer modes: the default project's winter modes 1, 2 and 3 only.
TEST(FlowCheckedPlacement, FewerModesNothingStarvesAndTheMinimumIsKept) {
  Project project = defaultProject();
  std::vector<Mode> kept;
  for (const Mode& m : project.modes)
    if (m.number <= 3) kept.push_back(m);
  project.modes = kept;
  const Outcome o = run(project, 60);
  EXPECT_GT(o.architectures, 0);
  EXPECT_EQ(o.starvedUnderMinimum, 0);
  EXPECT_EQ(o.failures, "");
}

// A pumped heater that warms the battery in mode 5.
TEST(FlowCheckedPlacement, BatteryHeaterNothingStarvesAndEveryArchitectureVerifies) {
  const Project project = loadProject(kProjects + "battery-heater.json");
  const Outcome o = run(project, 30);
  EXPECT_EQ(o.architectures, 30);
  EXPECT_EQ(o.starvedUnderMinimum, 0);
  EXPECT_EQ(o.failures, "");
}

}  // namespace
}  // namespace tmsarch
