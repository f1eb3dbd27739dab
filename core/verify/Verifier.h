#pragma once

#include <string>
#include <vector>

#include "model/Architecture.h"
#include "model/Project.h"

namespace tmsarch {

// Contract of the independent verifier (SPEC 6). Written apart from the
// enumerator and the valve placer: it shares only the data model.
struct VerificationIssue {
  int mode = 0;        // mode number, 0 for a structural problem
  std::string reason;  // "BAT (idle) lies on a loop with group {LCC,CAB}"
};

struct VerificationReport {
  bool ok() const { return issues.empty(); }
  std::vector<VerificationIssue> issues;
};

VerificationReport verifyArchitecture(const Project& project, const Architecture& arch);

}  // namespace tmsarch
