#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/model/Architecture.h"
#include "core/model/Project.h"

namespace tmsarch::test {

// The default project with only the given modes (in that order).
Project withModes(const Project& base, const std::vector<int>& modeNumbers);

// Four components P (pump), X, Y, Q (pump) and one mode {P->X, P->Y}.
Project fourComponentProject();

// Reduced-graph facts used by hand-worked expectations.
int junctionCount(const Architecture& arch);
int componentDegree(const Architecture& arch, int component);
// Sizes of the connected parts of the junction-to-junction lines, sorted.
std::vector<int> junctionLineComponentSizes(const Architecture& arch);

// Isomorphism by Boost.Graph on the line-subdivided simple graphs, with
// vertex invariants = colours (component index, junction, line).
bool boostIsomorphic(const Architecture& x, const Architecture& y);

// The same architecture with nodes and lines shuffled and line ends swapped.
Architecture relabelled(const Architecture& arch, std::uint64_t seed);

// The cycle condition (docs/method.md#conditions) on the preserved lines of every group of every mode, and the
// pairwise node-disjointness of a mode's groups; returns the problems found.
std::vector<std::string> routingProblems(const Project& project, const Architecture& arch);

}  // namespace tmsarch::test
