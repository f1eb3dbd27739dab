#include <gtest/gtest.h>

#include <set>

#include "enumerate/Enumerator.h"
#include "model/ProjectFile.h"
#include "valves/ValvePlacer.h"
#include "verify/Verifier.h"

namespace tmsarch {
namespace {

// SPEC 6 on the paper's setup: every unique architecture of the default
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
