#pragma once

#include <vector>

#include "core/model/Architecture.h"
#include "core/model/Project.h"

namespace tmsarch {

// Multi-way consolidation (docs/method.md#valve-placement, multi-way valves): which in-line valves of
// an architecture with its valve schedule merge into multi-port valves that
// sit in place of a junction piece. The per-mode state of a junction is the
// set of its lines that are open in the mode (unvalved lines always are).
//
// 3-way diverter: one common port and two outlets, placed at a degree-3
//   junction (the T piece) with two valved lines as outlets. Its positions
//   open outlet 1, outlet 2, or both; it cannot close both. It replaces the
//   two outlet valves exactly when no mode closes both outlet lines (the
//   junction's states are then positions of the diverter). A valve on the
//   common port, if any, stays in-line. Of the possible outlet pairs the
//   first in line order that fits is taken.
// 4-way rotary valve: four ports joined in two pairs, in one of the three
//   pairings {12|34}, {13|24}, {14|23}; placed at a degree-4 junction (the
//   cross) whose four lines all carry valves. A mode fits a pairing when its
//   open lines at the junction are at most two and lie in one pair, and the
//   mode still satisfies isolation and flow restriction (docs/method.md#conditions) once the other pair is joined too
//   (the rotary valve cannot close a port, so that pair connects: the check
//   splits the junction into the two pairs with all four lines open, on top
//   of the 4-way valves already accepted). It replaces the four valves when
//   every mode fits some pairing.
// Junctions of degree > 4 are not consolidated. A valve on a line between two
// multi-way valves is absorbed by both (each realises the line's state at its
// end); it counts once.
//
// Counts: a multi-way valve replaces its junction piece and the valves it
// absorbs, so multiwayFactor = in-line valves left + T- + cross-junctions,
// where each multi-way valve is counted in place of its junction piece.
struct MultiwayValve {
  enum class Type { ThreeWay, FourWay };
  Type type = Type::ThreeWay;
  int junction = -1;        // architecture node
  std::vector<int> lines;   // absorbed valved lines (the outlets for a 3-way), sorted
  std::vector<int> common;  // 3-way: the common port's line
  // 4-way: per mode, the pairing used: the line paired with lines[0] (the
  // other two form the second pair).
  std::vector<int> partnerOfFirst;
};

struct MultiwayConsolidation {
  std::vector<MultiwayValve> valves;
  int threeWay = 0;
  int fourWay = 0;
  int inlineAfterMerge = 0;  // valves not absorbed by a multi-way valve
};

// Uses ArchLine::valve and ModeRouting::closedValves of `arch`.
MultiwayConsolidation consolidateMultiwayValves(const Project& project, const Architecture& arch);

}  // namespace tmsarch
