#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tmsarch {

// A node of an architecture graph: a main component (degree exactly 2) or a
// junction (degree >= 3 in the reduced form).
struct ArchNode {
  enum class Kind { Component, Junction };
  Kind kind = Kind::Junction;
  int component = -1;  // index into Project::components for a component node
  bool operator==(const ArchNode&) const = default;
};

// A coolant line between two nodes, optionally carrying an on/off valve.
// A component's first incident line (in line order) is at its port a, the
// second at port b; swapping them is an isomorphism, so nothing depends on it
// but the side a pump is drawn on.
struct ArchLine {
  int a = -1;
  int b = -1;
  bool valve = false;
  double length_m = 1.0;  // a chain of k unit lines merged by reduction is k m
  bool operator==(const ArchLine&) const = default;
};

// One coolant group of a mode as routed in this architecture.
struct GroupRouting {
  std::vector<int> components;  // sorted component indices of the group
  int pump = -1;                // component index of the driving pump
  std::vector<int> lines;       // preserved lines O_i of this group (sorted line ids)
  bool operator==(const GroupRouting&) const = default;
};

struct ModeRouting {
  int mode = 0;                      // mode number
  std::vector<GroupRouting> groups;  // in ModeAnalysis group order
  std::vector<int> closedValves;     // sorted line ids whose valve is closed
  bool operator==(const ModeRouting&) const = default;
};

// Architectural complexity (docs/method.md#plant): the complexity factor is valves +
// T-junctions + cross-junctions after decomposition.
struct Complexity {
  int valves = 0;
  int tJunctions = 0;
  int crossJunctions = 0;
  int factor = 0;
  int lines = 0;
  double totalLineLength_m = 0;
  // Multi-way consolidation (docs/method.md#valve-placement, multi-way valves): in-line valves that
  // merge into 3-/4-way valves. A multi-way valve takes the place of its
  // junction piece and of the valves it absorbs, so `multiwayFactor` =
  // remaining in-line valves + T-junctions + cross-junctions (each multi-way
  // valve counted once, where its junction piece was).
  int threeWayValves = 0;
  int fourWayValves = 0;
  int inlineValvesAfterMerge = 0;
  int multiwayFactor = 0;
  bool operator==(const Complexity&) const = default;
};

// Where an architecture came from (docs/method.md#canonical-form).
struct ArchOrigin {
  std::vector<int> sequence;  // mode numbers in the order they were added
  std::uint64_t seed = 0;
  std::string policy;  // "first" | "random" | "all" | "exhaustive"
  bool operator==(const ArchOrigin&) const = default;
};

// Where the user put a node in the drawing (docs/method.md#files): Graphviz
// points (1/72 inch) with y upwards, the frame of a DOT file's pos attribute
// with inputscale=72. Only differences between positions mean anything;
// the drawing is moved to the origin when it is shown.
struct NodePosition {
  int node = -1;  // index into Architecture::nodes
  double x = 0;
  double y = 0;
  bool operator==(const NodePosition&) const = default;
};

// A reduced architecture (docs/method.md#plant, reduction), its per-mode routing and valves;
// the object exported as tmsarch-architecture/1 (docs/method.md#files).
struct Architecture {
  std::string id;  // "arch-001"
  ArchOrigin origin;
  std::vector<ArchNode> nodes;
  std::vector<ArchLine> lines;
  std::vector<ModeRouting> modes;  // in project mode order
  Complexity complexity;
  std::string canonicalForm;  // hex digest of the canonical labelling
  // Nodes the user placed, sorted by node; the others are placed by
  // Graphviz around them. Empty: Graphviz places every node.
  std::vector<NodePosition> positions;

  bool operator==(const Architecture&) const = default;
};

// The saved position of `node`, or null when Graphviz places it.
inline const NodePosition* savedPosition(const Architecture& arch, int node) {
  for (const NodePosition& p : arch.positions)
    if (p.node == node) return &p;
  return nullptr;
}

}  // namespace tmsarch
