#pragma once

#include <vector>

#include "core/enumerate/ModeRouter.h"
#include "core/enumerate/PortGraph.h"
#include "core/model/Architecture.h"
#include "core/model/ModeAnalysis.h"
#include "core/model/Project.h"

namespace tmsarch {

// Reduction (docs/method.md#plant) on the final port graph: junctions of degree <= 1 go with their
// line (repeatedly), degree-2 junctions are removed by joining their two
// lines. Returns the reduced Architecture: components first (project
// order), then the remaining junctions in port order; lines sorted by their
// lowest port; per-mode GroupRouting::lines = the reduced lines whose chains
// the group's cycles use. `routings` is indexed by mode index. Valves are not
// placed; complexity holds the junction pieces (docs/method.md#plant), lines and length.
//
// A chain holds at most one junction-to-junction line (every junction is a
// port junction, joined to its component), so a reduced line is one default
// line long; the formula below still sums the lines of the chain.
Architecture reduceArchitecture(const Project& project, const std::vector<ModeAnalysis>& analyses,
                                const PortGraph& graph, const std::vector<PortModeRouting>& routings);

// Only the reduced nodes and lines (no modes, no complexity): enough for the
// canonical form, and cheaper when most results turn out to be repeats.
Architecture reduceGraphOnly(const Project& project, const PortGraph& graph);

// T-junctions and crosses of a junction of degree d (docs/method.md#plant).
int tPiecesOfDegree(int degree);
int crossPiecesOfDegree(int degree);

}  // namespace tmsarch
