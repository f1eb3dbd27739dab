#include "core/enumerate/ModeRouter.h"

#include <algorithm>

#include "core/model/Diagnostic.h"

namespace tmsarch {

struct ModeRouter::Partial {
  PortGraph graph;
  std::vector<int> owner;
  PortModeRouting routing;
  bool addedLines = false;

  void take(const PortCycle& cycle, int group) {
    for (int code : cycle.newLines) graph.addLine(lineCodeLow(code), lineCodeHigh(code));
    addedLines = addedLines || !cycle.newLines.empty();
    for (int j : cycle.junctions) owner[j] = group;
    auto& g = routing.groups[group];
    g.lines.insert(g.lines.end(), cycle.lines.begin(), cycle.lines.end());
    g.components |= cycle.components;
  }
  Outcome finish() {
    for (auto& g : routing.groups) {
      std::sort(g.lines.begin(), g.lines.end());
      g.lines.erase(std::unique(g.lines.begin(), g.lines.end()), g.lines.end());
    }
    return {std::move(graph), std::move(routing), addedLines};
  }
};

ModeRouter::ModeRouter(const Project& project, const ModeAnalysis& analysis, std::string file)
    : project_(&project),
      file_(std::move(file)),
      modeIndex_(analysis.modeIndex),
      modeNumber_(project.modes[analysis.modeIndex].number),
      junctions_(2 * static_cast<int>(project.components.size())) {
  const Mode& mode = project.modes[analysis.modeIndex];
  for (const auto& group : analysis.groups) {
    GroupSpec spec;
    spec.components = group.components;
    for (int e : group.edges) {
      Edge edge;
      edge.a = mode.edges[e].from;
      edge.b = mode.edges[e].to;
      edge.edgeIndex = e;
      for (int c : analysis.allowed[e])
        if (c != edge.a && c != edge.b) edge.passThrough |= std::uint64_t{1} << c;
      spec.edges.push_back(edge);
    }
    groups_.push_back(std::move(spec));
  }
}

std::vector<int> ModeRouter::initialOwners() const {
  std::vector<int> owner(junctions_, -1);
  for (std::size_t g = 0; g < groups_.size(); ++g)
    for (int c : groups_[g].components) owner[PortGraph::portA(c)] = owner[PortGraph::portB(c)] = static_cast<int>(g);
  return owner;
}

CycleQuery ModeRouter::query(int group, int edgeInGroup, const std::vector<int>& owner) const {
  const Edge& e = groups_[group].edges[edgeInGroup];
  CycleQuery q;
  q.a = e.a;
  q.b = e.b;
  q.passThrough = e.passThrough;
  for (int j = 0; j < junctions_; ++j)
    if (owner[j] < 0 || owner[j] == group) q.junctions |= std::uint64_t{1} << j;
  return q;
}

void ModeRouter::fail(int group, int edgeInGroup) const {
  const Edge& e = groups_[group].edges[edgeInGroup];
  const auto& a = project_->components[e.a].id;
  const auto& b = project_->components[e.b].id;
  throw InputError(Diagnostic{file_, "/modes/" + std::to_string(modeIndex_) + "/edges/" + std::to_string(e.edgeIndex),
                              "mode " + std::to_string(modeNumber_) +
                                  " cannot be enabled: no coolant cycle can serve the heat transfer " + a + " -> " + b +
                                  " (it needs two distinct components, each with both ports free for its group)",
                              "make the heat transfer join two different components, or remove it"});
}

std::vector<PortCycle> ModeRouter::options(const PortGraph& graph, const CycleQuery& q, int group, int edgeInGroup,
                                           bool* needsLines) const {
  auto cheapest = cheapestCycle(graph, q);
  if (!cheapest) fail(group, edgeInGroup);
  const int count = static_cast<int>(cheapest->newLines.size());
  *needsLines = count > 0;
  if (count == 0) return {std::move(*cheapest)};
  auto list = minimumAugmentations(graph, q, count);
  if (list.empty()) fail(group, edgeInGroup);
  return list;
}

ModeRouter::Outcome ModeRouter::route(const PortGraph& graph, const AugmentationChooser& choose) const {
  Partial state{graph, initialOwners(), {modeIndex_, std::vector<PortGroupRouting>(groups_.size())}, false};
  for (int g = 0; g < groupCount(); ++g) {
    for (int e = 0; e < edgeCount(g); ++e) {
      bool needsLines = false;
      auto opts = options(state.graph, query(g, e, state.owner), g, e, &needsLines);
      const int pick = needsLines && opts.size() > 1 ? choose(static_cast<int>(opts.size())) : 0;
      state.take(opts[pick], g);
    }
  }
  return state.finish();
}

bool ModeRouter::enabled(const PortGraph& graph, PortModeRouting* routing) const {
  Partial state{graph, initialOwners(), {modeIndex_, std::vector<PortGroupRouting>(groups_.size())}, false};
  for (int g = 0; g < groupCount(); ++g) {
    for (int e = 0; e < edgeCount(g); ++e) {
      auto cycle = cheapestCycle(state.graph, query(g, e, state.owner));
      if (!cycle) fail(g, e);
      if (!cycle->newLines.empty()) return false;
      state.take(*cycle, g);
    }
  }
  if (routing) *routing = state.finish().routing;
  return true;
}

void ModeRouter::branch(Partial& state, int group, int edge, std::vector<Outcome>& out) const {
  if (group == groupCount()) {
    Partial copy = state;
    Outcome o = copy.finish();
    for (const auto& seen : out)
      if (seen.graph == o.graph) return;
    out.push_back(std::move(o));
    return;
  }
  const int nextGroup = edge + 1 == edgeCount(group) ? group + 1 : group;
  const int nextEdge = edge + 1 == edgeCount(group) ? 0 : edge + 1;
  bool needsLines = false;
  auto opts = options(state.graph, query(group, edge, state.owner), group, edge, &needsLines);
  for (const auto& cycle : opts) {
    Partial next = state;
    next.take(cycle, group);
    branch(next, nextGroup, nextEdge, out);
  }
}

std::vector<ModeRouter::Outcome> ModeRouter::routeAll(const PortGraph& graph) const {
  Partial state{graph, initialOwners(), {modeIndex_, std::vector<PortGroupRouting>(groups_.size())}, false};
  std::vector<Outcome> out;
  if (groups_.empty()) {
    out.push_back(state.finish());
    return out;
  }
  branch(state, 0, 0, out);
  return out;
}

}  // namespace tmsarch
