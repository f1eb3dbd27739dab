#include <gtest/gtest.h>

#include <set>

#include "core/enumerate/Enumerator.h"
#include "core/model/ProjectFile.h"
#include "core/valves/ValvePlacer.h"
#include "core/valves/ValveProblem.h"
#include "core/valves/ValveSearch.h"
#include "core/verify/Verifier.h"

namespace tmsarch {
namespace {

// Verification (docs/method.md#verification) on the paper's setup: every unique architecture of the default
// 150-sequence run, with its valves placed, passes the independent verifier
// in all 13 modes (topology and hydraulics).
TEST(DefaultRun, EveryArchitectureOfThe150SequenceRunVerifies) {
  const Project& project = defaultProject();
  EnumerationOptions options = enumerationOptions(project.study);
  options.sequences = 150;
  const EnumerationResult result = enumerateArchitectures(project, options);
  ASSERT_FALSE(result.architectures.empty());
  std::set<int> valveCounts;
  for (Architecture arch : result.architectures) {
    // The two exact valve searches agree on the optimum.
    const ValveProblem problem = makeValveProblem(project, arch);
    const auto hitting = findMinimumValves(project, problem, ValveSearchMethod::ImplicitHittingSet);
    const auto branching = findMinimumValves(project, problem, ValveSearchMethod::WitnessBranchAndBound);
    EXPECT_EQ(hitting.valves.size(), branching.valves.size()) << arch.id;
    EXPECT_TRUE(isFeasibleValveSet(project, problem, std::vector<char>(arch.lines.size(), 0)) ==
                hitting.valves.empty());
    placeValves(project, arch);
    valveCounts.insert(arch.complexity.valves);
    const VerificationReport report = verifyArchitecture(project, arch);
    std::string why;
    for (const auto& issue : report.issues) why += "\n  mode " + std::to_string(issue.mode) + ": " + issue.reason;
    EXPECT_TRUE(report.ok()) << arch.id << why;
  }
  std::cout << result.architectures.size() << " unique architectures, valves from " << *valveCounts.begin() << " to "
            << *valveCounts.rbegin() << "\n";
}

}  // namespace
}  // namespace tmsarch
