#pragma once

#include <cstdint>
#include <vector>

#include "model/Project.h"
#include "valves/ValveProblem.h"

namespace tmsarch {

// Exact minimum-cardinality feasible valve set (SPEC 4).
//
// Method: iterative deepening on k = |V| with a branch and bound below it.
// At a search node (valve set V, set F of lines fixed to stay unvalved) every
// mode is checked for violations of SPEC 2.2/2.3 with the lines of V closed
// where they are not preserved; each violation comes with a witness, the open
// lines not on O_i and not in F, one of which every feasible superset of V
// must close (the joining path or the loop plus its path to the group stays
// intact otherwise; feasibility is monotone in V). The node branches on the
// smallest witness: the j-th child adds its j-th line to V and fixes the
// lines before it in F, so the children partition the solutions and none is
// visited twice. Bound: a greedy packing of pairwise disjoint witnesses is a
// lower bound on the valves still needed; a node whose |V| plus that bound
// exceeds k is cut. The first k for which a feasible V exists is optimal.
struct ValveSearchResult {
  bool feasible = false;                    // false: O_i itself violates SPEC 2.2/2.3 in some mode
  std::vector<int> valves;                  // sorted line ids of the optimum
  std::vector<ValveViolation> unavoidable;  // when !feasible: the violations no valve can fix
  std::int64_t nodesVisited = 0;
};

ValveSearchResult findMinimumValves(const Project& project, const ValveProblem& problem);

// The lines open in `mode` under valve set `valves` (per line 0/1): a line is
// closed when it carries a valve and is not preserved in the mode.
std::vector<char> openLines(const ValveProblem& problem, int mode, const std::vector<char>& valves);

// Whether valve set `valves` makes every mode satisfy SPEC 2.2 and 2.3.
bool isFeasibleValveSet(const Project& project, const ValveProblem& problem, const std::vector<char>& valves);

}  // namespace tmsarch
