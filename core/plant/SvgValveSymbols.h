#pragma once

#include <string>
#include <vector>

#include "core/plant/ArchitectureLayout.h"

namespace tmsarch {

// Where a valve symbol goes on a Graphviz-drawn line.
struct ValveMark {
  int line = -1;        // architecture line: the SVG group <g id="L<line>">
  LayoutPoint at;       // Graphviz coordinates (y upwards)
  double angleDeg = 0;  // direction of the line there, as splineMidpoint gives it
  bool closed = false;  // grey fill; open valves are white with the line's colour
  std::string colour;   // stroke of an open valve
};

// Graphviz draws no valve: each mark becomes the application's bow-tie (two
// triangles meeting at their tips, across the line), a
// <path class="valve-symbol open|closed"> appended to its line's group.
// Graphviz's SVG writes a graph point (x, y) as (x, -y) inside its graph
// group, so the symbol uses that frame too.
std::string addValveSymbols(const std::string& svg, const std::vector<ValveMark>& marks);

}  // namespace tmsarch
