#pragma once

#include "core/model/Architecture.h"
#include "core/model/Project.h"

namespace tmsarch {

// Pieces a junction of degree d >= 3 becomes in the plant (docs/method.md#plant, junction pieces):
// floor((d-2)/2) crosses and (d-2) mod 2 Ts, the fewest pieces (a degree-3
// junction is one T, degree 4 one cross, degree 5 one T and one cross).
// Junctions of degree <= 2 become no piece.
struct JunctionPieces {
  int tees = 0;
  int crosses = 0;
};
JunctionPieces junctionPieces(int degree);

// Complexity (docs/method.md#plant) of an architecture with its valves and schedule placed:
// valves, T- and cross-junctions after decomposition, factor, lines, total
// length, and the multi-way consolidation figures (MultiwayValves.h).
Complexity architectureComplexity(const Project& project, const Architecture& arch);

}  // namespace tmsarch
