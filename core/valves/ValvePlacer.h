#pragma once

#include "core/model/Architecture.h"
#include "core/model/Project.h"
#include "core/valves/ValveProblem.h"

namespace tmsarch {

// Contract of the valve stage (docs/method.md#valve-placement): places a minimum-cardinality feasible
// valve set on `arch` (ArchLine::valve), fills ModeRouting::closedValves and
// the complexity (including the multi-way consolidation figures).
void placeValves(const Project& project, Architecture& arch);

// Puts valve set `valveLines` (line ids) on `arch` with its schedule (a valve
// is closed in every mode that does not preserve its line) and recomputes the
// complexity. Used by placeValves and by the flow check that adds valves.
void applyValveSet(const Project& project, const ValveProblem& problem, const std::vector<int>& valveLines,
                   Architecture& arch);

}  // namespace tmsarch
