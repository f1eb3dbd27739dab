#pragma once

#include <vector>

#include "core/model/Architecture.h"
#include "core/model/ModeAnalysis.h"
#include "core/model/Project.h"
#include "core/verify/Verifier.h"

namespace tmsarch {

// Structural checks of an architecture against its project: references,
// component degree exactly 2, mode list, groups and driving pumps as the
// project defines them, preserved and closed lines that exist, closed valves
// only on valved lines and never on a preserved line, stored complexity.
// Returns false when the architecture cannot be turned into a plant (the mode
// checks are then skipped); the issues go to `issues` either way.
bool checkStructure(const Project& project, const Architecture& arch, const std::vector<ModeAnalysis>& analyses,
                    std::vector<VerificationIssue>& issues);

}  // namespace tmsarch
