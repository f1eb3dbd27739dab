#include "core/verify/PlantModeCheck.h"

#include <algorithm>
#include <deque>
#include <numeric>

#include "core/verify/VerifyText.h"

namespace tmsarch {
namespace {

// Open elements of one mode as an undirected multigraph on the plant nodes.
struct OpenGraph {
  std::vector<std::vector<int>> incident;  // per node: open element ids
  const PlantNetwork* plant = nullptr;
  int other(int element, int node) const {
    const PlantElement& e = plant->elements[element];
    return e.from == node ? e.to : e.from;
  }
};

OpenGraph openGraph(const PlantNetwork& plant, const PlantMode& mode) {
  OpenGraph g;
  g.plant = &plant;
  g.incident.assign(plant.nodes.size(), {});
  for (std::size_t e = 0; e < plant.elements.size(); ++e) {
    if (!mode.open[e]) continue;
    g.incident[plant.elements[e].from].push_back(static_cast<int>(e));
    g.incident[plant.elements[e].to].push_back(static_cast<int>(e));
  }
  return g;
}

// Depth-first search for a simple path from `start` to `goal` that avoids
// `skip` and the excluded elements and passes every required element; closed
// with `skip` itself it is a simple cycle through it.
class CycleSearch {
 public:
  CycleSearch(const OpenGraph& g, std::vector<char> excluded, std::vector<int> required)
      : g_(g), excluded_(std::move(excluded)), required_(std::move(required)), onPath_(g.incident.size(), 0) {
    std::sort(required_.begin(), required_.end());
    required_.erase(std::unique(required_.begin(), required_.end()), required_.end());
  }

  bool cycleThrough(int element) {
    const PlantElement& e = g_.plant->elements[element];
    if (excluded_[element]) return false;
    excluded_[element] = 1;
    goal_ = e.from;
    onPath_[e.to] = 1;
    countRequired(element, +1);
    const bool found = extend(e.to);
    return found;
  }
  bool exhausted() const { return steps_ >= kMaxSteps; }

 private:
  static constexpr long kMaxSteps = 5'000'000;

  void countRequired(int element, int delta) {
    if (std::find(required_.begin(), required_.end(), element) != required_.end()) seen_ += delta;
  }

  // Depth-first with an explicit stack: an architecture of many thousands
  // of lines must not need a call per line on the C++ stack
  // (docs/method.md#faults). The order of exploration is the recursive one.
  // An element joining two nodes already on the path cannot lead anywhere
  // new, and the goal is never on the path, so the node marks alone keep the
  // path simple.
  bool extend(int start) {
    struct Frame {
      int node;
      std::size_t next;  // next incident element to try
      int via;           // element that reached `node` (-1 for the start)
    };
    std::vector<Frame> stack{{start, 0, -1}};
    if (++steps_ >= kMaxSteps) return false;
    while (!stack.empty()) {
      Frame& frame = stack.back();
      const std::vector<int>& incident = g_.incident[frame.node];
      if (frame.next == incident.size()) {
        if (frame.via >= 0) {
          countRequired(frame.via, -1);
          onPath_[frame.node] = 0;
        }
        stack.pop_back();
        continue;
      }
      const int element = incident[frame.next++];
      if (excluded_[element] || element == frame.via) continue;
      const int next = g_.other(element, frame.node);
      if (next == goal_) {
        countRequired(element, +1);
        const bool complete = seen_ == static_cast<int>(required_.size());
        countRequired(element, -1);
        if (complete) return true;
        continue;
      }
      if (onPath_[next]) continue;
      if (++steps_ >= kMaxSteps) return false;
      onPath_[next] = 1;
      countRequired(element, +1);
      stack.push_back({next, 0, element});
    }
    return false;
  }

  const OpenGraph& g_;
  std::vector<char> excluded_;
  std::vector<int> required_;
  std::vector<char> onPath_;
  int goal_ = -1;
  int seen_ = 0;
  long steps_ = 0;
};

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

bool connectedWithout(const OpenGraph& g, int from, int to, int skip) {
  std::vector<char> seen(g.incident.size(), 0);
  std::deque<int> queue{from};
  seen[from] = 1;
  while (!queue.empty()) {
    int u = queue.front();
    queue.pop_front();
    if (u == to) return true;
    for (int e : g.incident[u]) {
      if (e == skip) continue;
      int v = g.other(e, u);
      if (!seen[v]) {
        seen[v] = 1;
        queue.push_back(v);
      }
    }
  }
  return false;
}

}  // namespace

void checkPlantMode(const Project& project, const PlantNetwork& plant, int modeIndex, const ModeAnalysis& analysis,
                    std::vector<VerificationIssue>& issues) {
  const PlantMode& pm = plant.modes[modeIndex];
  const Mode& mode = project.modes[modeIndex];
  const int number = mode.number;
  const OpenGraph g = openGraph(plant, pm);
  const int componentCount = static_cast<int>(project.components.size());

  std::vector<int> deviceOf(componentCount, -1), pumpOf(componentCount, -1);
  for (std::size_t e = 0; e < plant.elements.size(); ++e) {
    const PlantElement& el = plant.elements[e];
    if (el.component < 0 || el.component >= componentCount) continue;
    if (el.kind == ElementKind::Component) deviceOf[el.component] = static_cast<int>(e);
    if (el.kind == ElementKind::Pump) pumpOf[el.component] = static_cast<int>(e);
  }

  // Cycle condition (docs/method.md#conditions): a simple cycle through A, B and the driving pump inside allowed(A, B).
  for (std::size_t k = 0; k < mode.edges.size(); ++k) {
    const HeatTransfer& edge = mode.edges[k];
    const int group = analysis.groupOf[edge.from];
    const int pump = group >= 0 ? analysis.groups[group].drivingPump : -1;
    const std::string what = "no loop through " + componentText(project, edge.from) + " and " +
                             componentText(project, edge.to) + " with pump " + componentText(project, pump) +
                             " inside " + groupText(project, analysis.allowed[k]);
    if (deviceOf[edge.from] < 0 || deviceOf[edge.to] < 0 || pump < 0 || pumpOf[pump] < 0) {
      issues.push_back({number, what + " (component or pump missing)"});
      continue;
    }
    std::vector<char> excluded(plant.elements.size(), 0);
    for (std::size_t e = 0; e < plant.elements.size(); ++e) {
      const int c = plant.elements[e].component;
      if (c >= 0 && !std::binary_search(analysis.allowed[k].begin(), analysis.allowed[k].end(), c)) excluded[e] = 1;
      if (!pm.open[e]) excluded[e] = 1;
    }
    CycleSearch search(g, excluded, {deviceOf[edge.to], deviceOf[pump], pumpOf[pump]});
    if (!search.cycleThrough(deviceOf[edge.from]))
      issues.push_back({number, what + (search.exhausted() ? " (search limit reached)" : "")});
  }

  // Isolation (docs/method.md#conditions): groups lie in different connected parts.
  std::vector<int> parent(plant.nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t e = 0; e < plant.elements.size(); ++e)
    if (pm.open[e]) parent[findRoot(parent, plant.elements[e].from)] = findRoot(parent, plant.elements[e].to);
  auto partOf = [&](int c) { return deviceOf[c] >= 0 ? findRoot(parent, plant.elements[deviceOf[c]].from) : -1; };
  std::vector<int> groupOfPart(plant.nodes.size(), -1);
  for (std::size_t gi = 0; gi < analysis.groups.size(); ++gi) {
    std::vector<int> parts;
    for (int c : analysis.groups[gi].components)
      if (partOf(c) >= 0) parts.push_back(partOf(c));
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    for (int part : parts) {
      const int otherGroup = groupOfPart[part];
      if (otherGroup >= 0 && otherGroup != static_cast<int>(gi))
        issues.push_back({number, "groups " + groupText(project, analysis.groups[otherGroup].components) + " and " +
                                      groupText(project, analysis.groups[gi].components) + " share coolant"});
      else
        groupOfPart[part] = static_cast<int>(gi);
    }
  }

  // Flow restriction (docs/method.md#conditions): no idle component on a loop in a part that holds a group.
  for (int c : analysis.idle) {
    const int device = deviceOf[c];
    if (device < 0 || !pm.open[device]) continue;
    const int part = partOf(c);
    if (groupOfPart[part] < 0) continue;
    const PlantElement& el = plant.elements[device];
    if (connectedWithout(g, el.from, el.to, device))
      issues.push_back({number, componentText(project, c) + " (idle) lies on a loop with group " +
                                    groupText(project, analysis.groups[groupOfPart[part]].components)});
  }

  // Only the driving pumps run.
  std::vector<int> expected, actual = pm.activePumps;
  for (const Group& group : analysis.groups)
    if (group.drivingPump >= 0 && pumpOf[group.drivingPump] >= 0) expected.push_back(pumpOf[group.drivingPump]);
  std::sort(expected.begin(), expected.end());
  std::sort(actual.begin(), actual.end());
  if (expected != actual) issues.push_back({number, "the running pumps are not the groups' driving pumps"});
}

}  // namespace tmsarch
