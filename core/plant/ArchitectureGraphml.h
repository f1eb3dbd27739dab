#pragma once

#include <string>
#include <vector>

#include "core/model/Architecture.h"
#include "core/model/Project.h"
#include "core/plant/ExportedMode.h"

namespace tmsarch {

// GraphML export of an architecture for graph tools that know nothing of
// ports (NetworkX, yEd; docs/method.md#files). Every attribute is a plain
// GraphML <key>:
//  - nodes: each architecture node (id as in the architecture file) with
//    kind "component" or "junction", component, name, component_kind, pump,
//    pump_side, degree; each component port as a node of its own (kind
//    "port", id "LCC.a"/"LCC.b": the component's first line in line order is
//    at port a, the second at b) joined to its component by an edge of kind
//    "port";
//  - line edges (kind "line", id "L<line>", from line.a's end to line.b's):
//    line, valve, valve_id ("V<k>"), length_m, closed_in (the mode numbers
//    whose schedule closes the valve, space-separated);
//  - per mode N written: mode_N_open on every edge (false only for a valve
//    the mode closes), mode_N_group on lines and components (the
//    "+"-joined component set of the group whose loop holds it, empty when
//    none), and mode_N_flow_Lpm on lines when flows are given.
std::string architectureToGraphml(const Project& project, const Architecture& arch,
                                  const std::vector<ExportedMode>& modes);
// Every mode, without flows.
std::string architectureToGraphml(const Project& project, const Architecture& arch);

}  // namespace tmsarch
