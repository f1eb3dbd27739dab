#pragma once

#include <string>
#include <vector>

#include "core/hydraulics/HydraulicSolver.h"
#include "core/model/Architecture.h"
#include "core/model/Project.h"
#include "core/plant/PlantNetwork.h"

namespace tmsarch {

// The flow in each line of an architecture in one mode, as the drawings,
// the exports and the UI show it (docs/method.md#hydraulics).
struct LineFlows {
  bool ok = false;
  std::string error;             // why not, when !ok
  std::vector<double> flow_Lpm;  // per architecture line, positive from line.a to line.b
};

// Per architecture line: the flow of the solution in L/min, positive from
// line.a to line.b (the plant orients its line elements along the pump's
// circulation, so the sign is turned back to the file's a -> b).
std::vector<double> lineFlowsOf(const Architecture& arch, const PlantNetwork& plant, const HydraulicSolution& h);

// Builds the plant of `arch` and solves mode `modeIndex` (into Project::modes).
// Never throws for a bad architecture: the reason is in `error`.
LineFlows lineFlowsInMode(const Project& project, const Architecture& arch, int modeIndex);

}  // namespace tmsarch
