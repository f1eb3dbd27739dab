#pragma once

#include <string>
#include <vector>

#include "core/model/Architecture.h"
#include "core/model/Project.h"

namespace tmsarch {

// The reduced graph of an architecture with, per mode, what each node is
// (a group's component, an idle component, a junction) and which lines are
// preserved (O_i, docs/method.md#valve-placement). The valve placer and the multi-way consolidation
// check isolation and flow restriction (docs/method.md#conditions) on it.
struct ValveProblem {
  static constexpr int kJunction = -2;
  static constexpr int kIdle = -1;

  struct ModeTerminals {
    int modeNumber = 0;
    std::vector<int> label;       // per node: group index, kIdle or kJunction
    std::vector<char> preserved;  // per line: on O_i
  };

  int nodeCount = 0;
  std::vector<int> component;              // per node: component index, -1 for a junction
  std::vector<int> lineA, lineB;           // endpoints per line
  std::vector<std::vector<int>> incident;  // per node: incident line ids (a self-loop twice)
  std::vector<ModeTerminals> modes;        // in project mode order
};

// Throws InputError (naming the architecture and the place) when the
// architecture's lines or routing do not fit the project.
ValveProblem makeValveProblem(const Project& project, const Architecture& arch);

// A violation of isolation or flow restriction (docs/method.md#conditions) in one mode and its witness: the lines that
// are open and may still be closed (`branchable`), of which every feasible
// valve set that keeps the other open lines open must close at least one.
struct ValveViolation {
  int mode = -1;                // index into ValveProblem::modes
  std::vector<int> branchable;  // sorted line ids
  std::string reason;
};

// Every violation of mode `mode` (one per pair of joined groups' part and one
// per idle component on a loop). `open[l]` says whether line l is open in the
// mode; `branchable[l]` whether closing it is still an option (it is then
// part of a witness), which lines on O_i never are.
// `describe` = false leaves the reasons empty (the search needs only witnesses).
std::vector<ValveViolation> modeViolations(const Project& project, const ValveProblem& problem, int mode,
                                           const std::vector<char>& open, const std::vector<char>& branchable,
                                           bool describe = true);

}  // namespace tmsarch
