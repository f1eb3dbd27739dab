#pragma once

#include "core/model/Architecture.h"
#include "core/model/Project.h"

namespace tmsarch::testing {

// The default project restricted to modes 1 and 3 (winter: HP heats cabin
// and battery; cabin heated while DT and battery reject to RAD2).
Project modes1And3Project();

// A hand-drawn architecture that enables modes 1 and 3 of modes1And3Project():
// LCC and CAB between junctions JA/JB; BAT between JC/JD, which reach JB/JA
// (lines 6, 7) and the RAD2/DT pair at JE/JF (lines 8, 9); RAD1 and CHL in
// their own loop. Six degree-3 junctions, 16 lines, routing filled, no valves.
// Its minimum valve set has 4 valves: mode 3 needs lines 6 and 7 closed, and
// in mode 1 the idle DT/RAD2 loop needs two cuts.
Architecture handArchitecture(const Project& project);

// handArchitecture with the valve set {6, 7, 8, 9} and its schedule (mode 1
// closes 8, 9; mode 3 closes 6, 7) and the complexity filled.
Architecture handArchitectureWithValves(const Project& project);

}  // namespace tmsarch::testing
