#pragma once

#include <string>
#include <vector>

#include "core/model/Architecture.h"

namespace tmsarch {

// The simulation-ready network of one architecture (docs/method.md#plant): every line,
// component, valve and pump is a two-terminal element between plant nodes.
// Junctions of degree > 4 are decomposed into T (3-port) and cross (4-port)
// pieces joined by short connector lines.
enum class PlantNodeKind {
  ComponentPort,  // where a component (or its pump) meets a line
  TJunction,
  CrossJunction,
  Joint,  // between two elements in series (pump-component, line-valve, connector)
};

struct PlantNode {
  PlantNodeKind kind = PlantNodeKind::Joint;
  int archNode = -1;  // reduced-architecture node it came from, -1 for joints
  std::string label;  // "T3", "X1", "LCC.a", "J7"
};

enum class ElementKind { Component, Pump, Valve, Line, Connector };

struct PlantElement {
  ElementKind kind = ElementKind::Line;
  int from = -1;  // plant node; positive flow goes from -> to
  int to = -1;
  int component = -1;   // Component and Pump: component index
  int archLine = -1;    // Line and Valve: reduced-architecture line id
  double length_m = 0;  // Line and Connector
  // Fitting loss coefficients (T, cross) attributed to this element by the
  // plant builder, added to the element's own loss.
  double fittingK = 0;
  std::string label;  // "L4", "V2", "P:CHL", "LCC"
};

// The state of the plant in one mode.
struct PlantMode {
  int mode = 0;                  // mode number
  std::vector<bool> open;        // per element: false for a closed valve
  std::vector<int> activePumps;  // element indices of the driving pumps
  // Per driving pump (parallel to activePumps): its shut-off head as a
  // fraction of the rated head, (speed / rated speed)^2 by the affinity
  // laws (docs/method.md#tuning). Empty: every pump at its rated curve.
  std::vector<double> pumpHeadFraction;
  std::vector<int> groupOfComponent;  // per component: group index in ModeRouting, -1 idle
};

struct PlantNetwork {
  std::vector<PlantNode> nodes;
  std::vector<PlantElement> elements;
  std::vector<PlantMode> modes;  // in project mode order
  Complexity complexity;
};

}  // namespace tmsarch
