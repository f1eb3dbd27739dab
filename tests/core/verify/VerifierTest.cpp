#include <gtest/gtest.h>

#include "core/valves/ArchitectureComplexity.h"
#include "core/verify/Verifier.h"
#include "tests/core/valves/HandArchitectures.h"

namespace tmsarch {
namespace {

std::string describe(const VerificationReport& r) {
  std::string out;
  for (const auto& i : r.issues) out += "  mode " + std::to_string(i.mode) + ": " + i.reason + "\n";
  return out;
}

bool hasIssue(const VerificationReport& r, int mode, const std::string& text) {
  for (const auto& i : r.issues)
    if (i.mode == mode && i.reason.find(text) != std::string::npos) return true;
  return false;
}

class HandVerifier : public ::testing::Test {
 protected:
  Project project = testing::modes1And3Project();
  Architecture arch = testing::handArchitectureWithValves(project);
  int lineId(int a, int b) const {
    for (std::size_t l = 0; l < arch.lines.size(); ++l)
      if (arch.lines[l].a == a && arch.lines[l].b == b) return static_cast<int>(l);
    return -1;
  }
};

TEST_F(HandVerifier, HandArchitecturePassesTopologyAndHydraulics) {
  const VerificationReport r = verifyArchitecture(project, arch);
  EXPECT_TRUE(r.ok()) << describe(r);
}

TEST_F(HandVerifier, ValveOpenedWhereItMustCloseJoinsTwoGroups) {
  arch.modes[1].closedValves = {7};  // mode 3 leaves line 6 open: JB (LCC, CAB) reaches JC (BAT)
  const VerificationReport r = verifyArchitecture(project, arch);
  EXPECT_TRUE(hasIssue(r, 3, "groups {BAT,DT,RAD2} and {LCC,CAB} share coolant")) << describe(r);
  EXPECT_FALSE(hasIssue(r, 1, "")) << describe(r);
}

TEST_F(HandVerifier, ValveClosedOnANeededLineBreaksTheLoop) {
  arch.modes[0].closedValves = {6, 8, 9};  // mode 1 closes JC - JB, BAT's way to LCC
  const VerificationReport r = verifyArchitecture(project, arch);
  EXPECT_TRUE(hasIssue(r, 1, "no loop through LCC and BAT with pump LCC inside {LCC,CAB,BAT}")) << describe(r);
  EXPECT_TRUE(hasIssue(r, 1, "valve on line 6 is closed but the line is on a group's preserved loop")) << describe(r);
}

TEST_F(HandVerifier, LineClosedWithoutValveIsRejected) {
  arch.modes[0].closedValves = {0, 8, 9};
  const VerificationReport r = verifyArchitecture(project, arch);
  EXPECT_TRUE(hasIssue(r, 1, "line 0 is closed but has no valve")) << describe(r);
}

TEST_F(HandVerifier, IdleComponentLeftOnALoopIsRejected) {
  arch.modes[0].closedValves = {};  // mode 1 keeps lines 8, 9 open: DT and RAD2 circulate with the LCC group
  const VerificationReport r = verifyArchitecture(project, arch);
  EXPECT_TRUE(hasIssue(r, 1, "DT (idle) lies on a loop with group {LCC,CAB,BAT}")) << describe(r);
  EXPECT_TRUE(hasIssue(r, 1, "RAD2 (idle) lies on a loop with group {LCC,CAB,BAT}")) << describe(r);
  EXPECT_FALSE(hasIssue(r, 3, "")) << describe(r);
}

TEST_F(HandVerifier, UnvalvedLineBetweenGroupsJoinsThem) {
  arch.lines.push_back(ArchLine{8, 11, false, 1});  // JB - JE, no valve
  arch.complexity = architectureComplexity(project, arch);
  const VerificationReport r = verifyArchitecture(project, arch);
  EXPECT_TRUE(hasIssue(r, 3, "groups {BAT,DT,RAD2} and {LCC,CAB} share coolant")) << describe(r);
  EXPECT_TRUE(hasIssue(r, 1, "DT (idle) lies on a loop with group {LCC,CAB,BAT}")) << describe(r);
}

TEST_F(HandVerifier, ComponentOfDegreeThreeIsAStructuralIssue) {
  arch.lines.push_back(ArchLine{project.componentIndex("CAB"), 7, false, 1});
  arch.complexity = architectureComplexity(project, arch);
  const VerificationReport r = verifyArchitecture(project, arch);
  EXPECT_TRUE(hasIssue(r, 0, "component CAB has degree 3, must be 2")) << describe(r);
}

TEST_F(HandVerifier, WrongDrivingPumpAndStaleComplexityAreReported) {
  arch.modes[1].groups[0].pump = project.componentIndex("DT");
  arch.complexity.valves = 3;
  const VerificationReport r = verifyArchitecture(project, arch);
  EXPECT_TRUE(hasIssue(r, 3, "group {BAT,DT,RAD2} runs pump DT, its driving pump is RAD2")) << describe(r);
  EXPECT_TRUE(hasIssue(r, 0, "stored complexity (valves 3")) << describe(r);
}

TEST_F(HandVerifier, HydraulicCheckFindsAGroupComponentWithoutFlow) {
  // Tighten the flow threshold beyond any pump's reach: every group component then "carries no flow",
  // which shows the hydraulic check runs and reads the solved flows.
  VerificationOptions options;
  options.minGroupFlow_Lpm = 1e6;
  const VerificationReport r = verifyArchitectureWith(project, arch, options);
  EXPECT_TRUE(hasIssue(r, 1, "LCC of group {LCC,CAB,BAT} carries no flow")) << describe(r);
  options.hydraulics = false;
  EXPECT_TRUE(verifyArchitectureWith(project, arch, options).ok());
}

}  // namespace
}  // namespace tmsarch
