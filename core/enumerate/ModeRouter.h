#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/enumerate/CycleSearch.h"
#include "core/enumerate/PortGraph.h"
#include "core/model/ModeAnalysis.h"
#include "core/model/Project.h"

namespace tmsarch {

// The port-graph parts a group's cycles use in one mode: its lines and the
// components it passes (each with its two links). Reduction turns them into
// the preserved reduced lines O_i of the valve placer.
struct PortGroupRouting {
  std::vector<int> lines;        // sorted unique line codes
  std::uint64_t components = 0;  // bit c: component c is passed
  bool operator==(const PortGroupRouting&) const = default;
};

struct PortModeRouting {
  int modeIndex = -1;
  std::vector<PortGroupRouting> groups;  // in ModeAnalysis group order
  bool operator==(const PortModeRouting&) const = default;
};

// Picks one of n minimum augmentations (0 <= result < n): the branching
// policies `first` and `random` of docs/method.md#policies.
using AugmentationChooser = std::function<int(int n)>;

// Adds one mode to a port graph (docs/method.md#enumeration): reserves each group's ports,
// routes the groups in ModeAnalysis order and their edges in input order,
// augmenting with the fewest new lines where no admissible cycle exists.
class ModeRouter {
 public:
  struct Outcome {
    PortGraph graph;
    PortModeRouting routing;
    bool addedLines = false;
  };

  // `file` names the project in diagnostics.
  ModeRouter(const Project& project, const ModeAnalysis& analysis, std::string file);

  int modeIndex() const { return modeIndex_; }
  int modeNumber() const { return modeNumber_; }

  // One outcome, each tie between minimum augmentations decided by `choose`.
  // Throws InputError when an edge admits no cycle even with new lines.
  Outcome route(const PortGraph& graph, const AugmentationChooser& choose) const;
  // Every outcome of branching over all minimum augmentations of every edge
  // (policy `all`), distinct by resulting graph, in branch order.
  std::vector<Outcome> routeAll(const PortGraph& graph) const;
  // True when the graph enables the mode without new lines; fills *routing.
  bool enabled(const PortGraph& graph, PortModeRouting* routing) const;

  // The query for edge `e` of group `g` given the junctions reserved so far
  // (owner[j] = group index or -1); exposed for tests.
  CycleQuery query(int group, int edgeInGroup, const std::vector<int>& owner) const;
  std::vector<int> initialOwners() const;
  int groupCount() const { return static_cast<int>(groups_.size()); }
  int edgeCount(int group) const { return static_cast<int>(groups_[group].edges.size()); }

 private:
  struct Edge {
    int a = -1, b = -1;
    int edgeIndex = -1;  // index into Mode::edges
    std::uint64_t passThrough = 0;
  };
  struct GroupSpec {
    std::vector<int> components;
    std::vector<Edge> edges;
  };
  struct Partial;

  // The cheapest cycle of an edge and, when it needs new lines, the list of
  // minimum augmentations; throws when there is none.
  std::vector<PortCycle> options(const PortGraph& graph, const CycleQuery& q, int group, int edgeInGroup,
                                 bool* needsLines) const;
  void branch(Partial& state, int group, int edge, std::vector<Outcome>& out) const;
  [[noreturn]] void fail(int group, int edgeInGroup) const;

  const Project* project_;
  std::string file_;
  int modeIndex_ = -1;
  int modeNumber_ = 0;
  int junctions_ = 0;
  std::vector<GroupSpec> groups_;
};

}  // namespace tmsarch
