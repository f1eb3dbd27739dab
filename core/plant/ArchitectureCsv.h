#pragma once

#include <string>
#include <vector>

#include "core/model/Architecture.h"
#include "core/model/Project.h"
#include "core/plant/ExportedMode.h"

namespace tmsarch {

// The line table of an architecture for a spreadsheet (docs/method.md#files),
// one row per line in line order:
//   line,id,from,to,length_m,valve,valve_id,closed_in
// (from/to: node ids as in the architecture file; valve 1/0; valve_id
// "V<k>"; closed_in: the mode numbers that close the valve, space-separated),
// then for each mode N written its valve schedule and routing:
//   mode_N  "open" or "closed" for a valve, empty for a line without one,
//   mode_N_group  the "+"-joined component set whose loop holds the line,
//   mode_N_flow_Lpm  the flow from `from` to `to` (only when flows are given).
std::string architectureToCsv(const Project& project, const Architecture& arch, const std::vector<ExportedMode>& modes);

}  // namespace tmsarch
