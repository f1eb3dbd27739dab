#pragma once

#include <string>

#include "core/model/Architecture.h"
#include "core/model/Project.h"

namespace tmsarch {

// The Graphviz drawing of an architecture (valves and pumps marked) for the
// report's per-architecture pages; empty when Graphviz fails.
std::string reportArchitectureDrawing(const Project& project, const Architecture& arch);

}  // namespace tmsarch
