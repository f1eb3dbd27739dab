#pragma once

#include <vector>

#include "core/model/Diagnostic.h"
#include "core/model/Mode.h"

namespace tmsarch {

struct Project;

// One isolated body of coolant in a mode: a weakly connected component of
// the mode's constraint graph that has an edge (docs/method.md#modes-and-groups).
struct Group {
  std::vector<int> components;  // sorted component indices
  std::vector<int> edges;       // indices into Mode::edges, in input order
  int drivingPump = -1;         // component index whose pump runs
};

// Everything derived from one mode that the enumerator, the valve placer, the
// verifier and the simulation share.
struct ModeAnalysis {
  int modeIndex = -1;  // index into Project::modes
  // Groups in processing order: larger first, then by smallest component id
  // string (docs/method.md#modes-and-groups).
  std::vector<Group> groups;
  std::vector<int> idle;  // sorted component indices that belong to no group
  // groupOf[c] = index into groups, or -1 when component c is idle.
  std::vector<int> groupOf;
  // allowed[e] = sorted components the loop serving edge e may pass through:
  // {A, B} and the undirected neighbours of A or B (paper Eq. 3).
  std::vector<std::vector<int>> allowed;
};

// Derives groups, idle components, allowed sets and driving pumps.
// The driving pump of a group is a pumped component that is an endpoint of
// every edge of the group (so every required cycle passes it); when several
// qualify, the first in Project::pumpPriority. Problems (no pumped
// component, none common to all edges) are returned as diagnostics with
// JSON pointers into the project file; `file` names that file.
ModeAnalysis analyzeMode(const Project& project, int modeIndex, std::vector<Diagnostic>* problems,
                         const std::string& file = {});

// All modes; throws InputError listing every problem.
std::vector<ModeAnalysis> analyzeModes(const Project& project, const std::string& file = {});

}  // namespace tmsarch
