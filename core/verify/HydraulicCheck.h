#pragma once

#include <vector>

#include "core/model/ModeAnalysis.h"
#include "core/model/Project.h"
#include "core/plant/PlantNetwork.h"
#include "core/verify/Verifier.h"

namespace tmsarch {

// Verification (docs/method.md#verification): solves the mode's hydraulics and checks that every component of
// every group carries flow and that no idle component does.
void checkHydraulics(const Project& project, const PlantNetwork& plant, int modeIndex, const ModeAnalysis& analysis,
                     const VerificationOptions& options, std::vector<VerificationIssue>& issues);

}  // namespace tmsarch
