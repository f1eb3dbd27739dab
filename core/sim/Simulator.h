#pragma once

#include "model/Architecture.h"
#include "model/Progress.h"
#include "model/Project.h"
#include "plant/PlantNetwork.h"
#include "sim/DriveCycle.h"
#include "sim/ScenarioResult.h"

namespace tmsarch {

// Contract of the simulation stage (SPEC 7, 8, 9). Never throws for a
// simulation failure: it returns ok = false with the reason.
ScenarioResult simulateScenario(const Project& project, const Architecture& arch, const PlantNetwork& plant,
                                const Scenario& scenario, const DriveCycle& cycle, const CancelFlag* cancel = nullptr);

}  // namespace tmsarch
