#pragma once

#include <string>
#include <vector>

#include "model/Architecture.h"
#include "model/Project.h"

namespace tmsarch {

// What a drawing of an architecture shows.
struct ArchitectureView {
  // -1: the architecture alone (valves and pumps marked). A mode index (into
  // Project::modes): that mode's state, closed valves greyed and dashed,
  // each group's preserved loop and components in the group's colour, idle
  // components grey.
  int modeIndex = -1;
};

// What each node and line is in a view (shared by DOT and the layout).
struct ArchitectureViewState {
  std::vector<int> nodeGroup;    // per node: group index in the mode, -1 idle/junction/no mode
  std::vector<int> lineGroup;    // per line: first group whose preserved lines hold it, -1 none
  std::vector<char> lineClosed;  // per line: valve closed in the mode
  std::vector<int> valveNumber;  // per line: k of "V<k>", 0 without valve
};
ArchitectureViewState viewState(const Architecture& arch, const ArchitectureView& view);

// Colour of a mode's group g ("#rrggbb"), shared by DOT/SVG and the UI.
std::string groupColour(int group);

// Undirected DOT graph: nodes named by their file id ("LCC", "J3"), edges
// with id "L<line>" and, for valves, label "V<k>" (k counts valved lines in
// line order). Node attributes tell the kind: class="component|junction",
// pumped components have peripheries=2 and "pump" in their label.
std::string architectureToDot(const Project& project, const Architecture& arch, const ArchitectureView& view = {});

// SVG drawn by Graphviz with `engine` ("neato" or "dot").
std::string architectureToSvg(const Project& project, const Architecture& arch, const ArchitectureView& view = {},
                              const std::string& engine = "neato");

}  // namespace tmsarch
