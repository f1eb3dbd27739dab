#pragma once

#include <string>
#include <vector>

#include "core/model/Project.h"
#include "core/plant/PlantNetwork.h"

namespace tmsarch {

// Contract of the hydraulic stage (docs/method.md#hydraulics): quasi-static flows of one mode.
struct HydraulicSolution {
  bool converged = false;
  std::string error;                  // why not, when !converged
  std::vector<double> flow_m3_per_s;  // per plant element, positive from -> to
  std::vector<double> pressure_Pa;    // per plant node (gauge, reference node of each part = 0)
  std::vector<double> pumpPower_W;    // per plant element (non-zero for active pumps)
  int iterations = 0;
  std::vector<int> partOfNode;   // connected part of each node over the open elements
  std::vector<bool> partDriven;  // per part: holds an active pump (else it has zero flow)
};

// modeIndex indexes plant.modes (the builder keeps them in project mode
// order). Newton on node pressures with a backtracking line search, started
// from zero pressure; parts without an active pump get zero flow.
HydraulicSolution solveHydraulics(const Project& project, const PlantNetwork& plant, int modeIndex);

}  // namespace tmsarch
