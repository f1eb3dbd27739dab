#pragma once

#include <string>
#include <vector>

#include "core/model/Architecture.h"
#include "core/model/Project.h"
#include "core/plant/ArchitectureDot.h"

namespace tmsarch {

// A Graphviz layout as plain data for a UI to draw. Units are points
// (1/72 inch); y grows downwards (scene convention), origin at the top-left
// corner of the bounding box.
struct LayoutPoint {
  double x = 0;
  double y = 0;
};

struct NodeLayout {
  int archNode = -1;
  std::string id;     // "LCC", "J3"
  std::string label;  // as drawn, lines split by '\n' ("LCC", "pump")
  bool component = false;
  bool pumped = false;
  int group = -1;      // in a mode view: the group index in ModeRouting, -1 idle or junction
  std::string colour;  // the group's colour ("#rrggbb", groupColourSlots), empty without a group
  LayoutPoint centre;
  double width = 0;
  double height = 0;
  bool shown = true;  // false: left out of a mode-only view (ArchitectureView::modeOnly)
};

struct EdgeLayout {
  int archLine = -1;
  int tail = -1, head = -1;  // architecture nodes
  std::string label;         // "V2" for a valve, empty otherwise
  bool valve = false;
  bool closed = false;    // in a mode view: its valve is closed
  int group = -1;         // in a mode view: group whose preserved loop holds it, -1 none
  std::string colour;     // that group's colour ("#rrggbb"), empty without a group
  int flowDirection = 0;  // +1 flow from tail to head, -1 head to tail, 0 none shown (ArchitectureView flows)
  // Cubic B-spline control points as Graphviz gives them: p0, then triples
  // (c1, c2, p) per segment; a straight edge has 4 points.
  std::vector<LayoutPoint> spline;
  bool hasLabel = false;
  LayoutPoint labelPosition;
  bool shown = true;  // false: left out of a mode-only view (a closed line)
};

struct ArchitectureLayout {
  double width = 0;
  double height = 0;
  // The top-left corner in the frame of Architecture::positions (Graphviz
  // points, y up): a layout point p is at (origin.x + p.x, origin.y - p.y)
  // there, so a placed node's centre maps back to its saved position.
  LayoutPoint origin;
  std::vector<NodeLayout> nodes;  // in architecture node order
  std::vector<EdgeLayout> edges;  // in architecture line order
};

// The control points of a Graphviz edge "pos" ("e,x,y s,x,y x,y x,y ..."),
// arrow end points skipped, in Graphviz coordinates (y grows upwards).
std::vector<LayoutPoint> graphvizSplinePoints(const std::string& pos);

// The point halfway along a spline (by segment count) and the direction of
// the curve there in degrees (atan2(dy, dx) in the spline's coordinates).
LayoutPoint splineMidpoint(const std::vector<LayoutPoint>& spline, double* angleDeg);

// Lays the architecture out with Graphviz (`engine` "neato" or "dot").
// Throws std::runtime_error when Graphviz fails.
ArchitectureLayout layoutArchitecture(const Project& project, const Architecture& arch,
                                      const ArchitectureView& view = {}, const std::string& engine = "neato");

}  // namespace tmsarch
