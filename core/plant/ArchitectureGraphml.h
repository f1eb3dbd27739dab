#pragma once

#include <string>

#include "model/Architecture.h"
#include "model/Project.h"

namespace tmsarch {

// GraphML export of an architecture (SPEC 10) for graph tools: one node per
// architecture node (id as in the architecture file, "kind" component or
// junction, "pump" for pumped components), one undirected edge per line (id
// "L<line>", "valve", "length_m", and "closed_in" = the mode numbers whose
// schedule closes its valve, space-separated).
std::string architectureToGraphml(const Project& project, const Architecture& arch);

}  // namespace tmsarch
