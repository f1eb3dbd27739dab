#pragma once

#include <cstdint>
#include <vector>

#include "core/model/Project.h"
#include "core/valves/ValveProblem.h"

namespace tmsarch {

// Exact minimum-cardinality feasible valve set (docs/method.md#valve-placement).
//
// Witnesses. With valve set V, lines of V closed where they are not
// preserved, every violation of isolation or flow restriction (docs/method.md#conditions) in a mode comes with a
// witness: the non-preserved lines of the joining path, or of the loop through the idle component plus its path to the
// group. All of them are open, and every feasible valve set must contain one (else the path or loop stays intact);
// feasibility is monotone in V.
//
// Implicit hitting set (the default, up to 64 lines): keep the witnesses
// found so far; a minimum hitting set H of them (HittingSet.h, exact) is a
// lower bound on the optimum. If H is feasible it is optimal; otherwise its
// violations are new witnesses. Before solving again, H is extended greedily
// (one line of its smallest witness at a time) until feasible, which gathers
// more witnesses and gives an upper bound; the loop stops when the bounds
// meet.
//
// Witness branch and bound (beyond 64 lines, and as a cross-check):
// iterative deepening on k = |V|. A search node (V, and a set F of lines
// fixed to stay unvalved) branches on its smallest witness without F: the
// j-th child adds its j-th line to V and fixes the lines before it in F, so
// the children partition the solutions. A greedy packing of pairwise
// disjoint witnesses bounds the valves still needed; a node over budget k is
// cut. The first k for which a feasible V exists is optimal.
enum class ValveSearchMethod { Automatic, ImplicitHittingSet, WitnessBranchAndBound };

struct ValveSearchResult {
  bool feasible = false;                    // false: O_i alone breaks isolation or flow restriction in a mode
  std::vector<int> valves;                  // sorted line ids of the optimum
  std::vector<ValveViolation> unavoidable;  // when !feasible: the violations no valve can fix
  std::int64_t nodesVisited = 0;            // search nodes (branch and bound) or hitting-set nodes
  int rootLowerBound = 0;                   // branch and bound: the packing bound at the root
  int feasibilityChecks = 0;                // implicit hitting set: valve sets checked against all modes
};

ValveSearchResult findMinimumValves(const Project& project, const ValveProblem& problem,
                                    ValveSearchMethod method = ValveSearchMethod::Automatic);

// The lines open in `mode` under valve set `valves` (per line 0/1): a line is
// closed when it carries a valve and is not preserved in the mode.
std::vector<char> openLines(const ValveProblem& problem, int mode, const std::vector<char>& valves);

// Whether valve set `valves` makes every mode satisfy isolation and flow restriction (docs/method.md#conditions).
bool isFeasibleValveSet(const Project& project, const ValveProblem& problem, const std::vector<char>& valves);

}  // namespace tmsarch
