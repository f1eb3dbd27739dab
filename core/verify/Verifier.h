#pragma once

#include <string>
#include <vector>

#include "core/model/Architecture.h"
#include "core/model/Project.h"

namespace tmsarch {

// Contract of the independent verifier (docs/method.md#verification). Written apart from the
// enumerator and the valve placer: it shares only the data model.
struct VerificationIssue {
  int mode = 0;        // mode number, 0 for a structural problem
  std::string reason;  // "BAT (idle) lies on a loop with group {LCC,CAB}"
};

struct VerificationReport {
  bool ok() const { return issues.empty(); }
  std::vector<VerificationIssue> issues;
};

struct VerificationOptions {
  // Also solve each mode's hydraulics and check that every component of every
  // group carries flow and no idle component does.
  bool hydraulics = true;
  double minGroupFlow_Lpm = 0.1;   // a group's component must carry at least this
  double maxIdleFlow_Lpm = 0.001;  // an idle component at most this
};

VerificationReport verifyArchitecture(const Project& project, const Architecture& arch);
// The same with options (a separate name so that `verifyArchitecture` stays
// one function that can be stored in a std::function).
VerificationReport verifyArchitectureWith(const Project& project, const Architecture& arch,
                                          const VerificationOptions& options);

}  // namespace tmsarch
