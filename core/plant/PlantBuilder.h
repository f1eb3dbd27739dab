#pragma once

#include "core/model/Architecture.h"
#include "core/model/Project.h"
#include "core/plant/PlantNetwork.h"

namespace tmsarch {

// Contract of the plant stage (docs/method.md#plant): reduced architecture with valves ->
// simulation-ready network with junction pieces, pump and valve elements.
PlantNetwork buildPlant(const Project& project, const Architecture& arch);

}  // namespace tmsarch
