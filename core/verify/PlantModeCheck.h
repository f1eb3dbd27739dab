#pragma once

#include <vector>

#include "core/model/ModeAnalysis.h"
#include "core/model/Project.h"
#include "core/plant/PlantNetwork.h"
#include "core/verify/Verifier.h"

namespace tmsarch {

// The three conditions (docs/method.md#conditions) for one mode on the plant network with its closed valves
// removed. The loops are searched from scratch here (depth-first enumeration
// of simple cycles on the small plant graph), not taken from the routing.
void checkPlantMode(const Project& project, const PlantNetwork& plant, int modeIndex, const ModeAnalysis& analysis,
                    std::vector<VerificationIssue>& issues);

}  // namespace tmsarch
