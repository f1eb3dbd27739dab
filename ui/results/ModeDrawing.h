#pragma once

#include <QString>
#include <vector>

#include "core/model/Architecture.h"
#include "core/model/Project.h"
#include "core/plant/ArchitectureLayout.h"

namespace tmsarch::ui {

// A layout and the line flows of one architecture in one mode, computed off
// the GUI thread (Graphviz spline routing takes a good fraction of a second).
struct ModeDrawing {
  ArchitectureLayout layout;
  std::vector<double> flows_Lpm;  // per line, positive from line.a to line.b; empty without a mode or a solution
  QString error;                  // layout or hydraulics problem
};

// Safe on a pool thread: it reads only its arguments. `modeIndex` -1 lays
// out the architecture alone; `modeOnly` leaves the mode's closed branches
// out and lays out what remains (ArchitectureView::modeOnly).
ModeDrawing computeModeDrawing(const Project& project, const Architecture& arch, int modeIndex, bool modeOnly = false);

}  // namespace tmsarch::ui
