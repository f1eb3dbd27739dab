#include "core/valves/ValveProblem.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/model/Diagnostic.h"

namespace tmsarch {
namespace {

std::string archFile(const Architecture& arch) {
  return "<architecture " + (arch.id.empty() ? "?" : arch.id) + ">";
}

[[noreturn]] void fail(const Architecture& arch, const std::string& where, const std::string& message,
                       const std::string& fix) {
  throw InputError(Diagnostic{archFile(arch), where, message, fix});
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Reused buffers: the search calls the BFS thousands of times per
// architecture, and allocation dominated its cost.
struct BfsScratch {
  std::vector<int> dist, viaLine, viaNode, ring;
  std::vector<char> done;
};
thread_local BfsScratch scratch;

// Shortest path by the number of branchable lines (0-1 BFS) from any node
// with dist 0 in `sources` to the first node for which `isTarget` holds,
// through open lines and never through `avoid`. Returns the lines of the
// path, empty when no target is reachable (check `reached`).
template <class IsTarget>
std::vector<int> zeroOneBfs(const ValveProblem& p, const std::vector<int>& sources, IsTarget isTarget, int avoid,
                            const std::vector<char>& open, const std::vector<char>& branchable, bool* reached) {
  const int inf = std::numeric_limits<int>::max();
  BfsScratch& s = scratch;
  s.dist.assign(p.nodeCount, inf);
  s.viaLine.assign(p.nodeCount, -1);
  s.viaNode.assign(p.nodeCount, -1);
  s.done.assign(p.nodeCount, 0);
  // Every push is a source or a relaxation along one direction of a line.
  const std::size_t capacity = sources.size() + 2 * p.lineA.size() + 1;
  s.ring.resize(capacity);
  std::size_t head = 0, size = 0;
  auto pushBack = [&](int v) { s.ring[(head + size++) % capacity] = v; };
  auto pushFront = [&](int v) {
    head = (head + capacity - 1) % capacity;
    s.ring[head] = v;
    ++size;
  };
  for (int src : sources) {
    s.dist[src] = 0;
    pushBack(src);
  }
  *reached = false;
  while (size > 0) {
    const int u = s.ring[head];
    head = (head + 1) % capacity;
    --size;
    if (s.done[u]) continue;
    s.done[u] = 1;
    if (isTarget(u)) {
      std::vector<int> path;
      for (int x = u; s.viaLine[x] >= 0; x = s.viaNode[x]) path.push_back(s.viaLine[x]);
      *reached = true;
      return path;
    }
    for (int l : p.incident[u]) {
      if (!open[l]) continue;
      const int v = p.lineA[l] == u ? p.lineB[l] : p.lineA[l];
      if (v == avoid) continue;
      const int w = branchable[l] ? 1 : 0;
      if (s.dist[u] + w < s.dist[v]) {
        s.dist[v] = s.dist[u] + w;
        s.viaLine[v] = l;
        s.viaNode[v] = u;
        if (w)
          pushBack(v);
        else
          pushFront(v);
      }
    }
  }
  return {};
}

std::string groupName(const Project& project, const ValveProblem& p, int mode, int group) {
  std::string out = "{";
  bool first = true;
  for (int n = 0; n < p.nodeCount; ++n)
    if (p.modes[mode].label[n] == group) {
      out += (first ? "" : ",") + project.components[p.component[n]].id;
      first = false;
    }
  return out + "}";
}

void addBranchable(const std::vector<int>& lines, const std::vector<char>& branchable, std::vector<int>& into) {
  for (int l : lines)
    if (branchable[l]) into.push_back(l);
}

void normalize(std::vector<int>& lines) {
  std::sort(lines.begin(), lines.end());
  lines.erase(std::unique(lines.begin(), lines.end()), lines.end());
}

}  // namespace

ValveProblem makeValveProblem(const Project& project, const Architecture& arch) {
  ValveProblem p;
  p.nodeCount = static_cast<int>(arch.nodes.size());
  p.component.assign(p.nodeCount, -1);
  const int componentCount = static_cast<int>(project.components.size());
  std::vector<int> nodeOfComponent(componentCount, -1);
  for (int n = 0; n < p.nodeCount; ++n) {
    const ArchNode& node = arch.nodes[n];
    if (node.kind != ArchNode::Kind::Component) continue;
    if (node.component < 0 || node.component >= componentCount)
      fail(arch, "/nodes/" + std::to_string(n), "node refers to an unknown component",
           "use a component of the project's library");
    if (nodeOfComponent[node.component] >= 0)
      fail(arch, "/nodes/" + std::to_string(n), "component " + project.components[node.component].id + " appears twice",
           "keep one node per component");
    nodeOfComponent[node.component] = n;
    p.component[n] = node.component;
  }
  p.incident.assign(p.nodeCount, {});
  for (std::size_t l = 0; l < arch.lines.size(); ++l) {
    const ArchLine& line = arch.lines[l];
    if (line.a < 0 || line.a >= p.nodeCount || line.b < 0 || line.b >= p.nodeCount)
      fail(arch, "/lines/" + std::to_string(l), "line joins a node that does not exist", "join two listed nodes");
    p.lineA.push_back(line.a);
    p.lineB.push_back(line.b);
    p.incident[line.a].push_back(static_cast<int>(l));
    p.incident[line.b].push_back(static_cast<int>(l));
  }
  if (arch.modes.size() != project.modes.size())
    fail(arch, "/modes",
         "the architecture routes " + std::to_string(arch.modes.size()) + " modes, the project has " +
             std::to_string(project.modes.size()),
         "route every mode of the project, in project order");
  for (std::size_t m = 0; m < arch.modes.size(); ++m) {
    const ModeRouting& routing = arch.modes[m];
    const std::string where = "/modes/" + std::to_string(m);
    if (routing.mode != project.modes[m].number)
      fail(arch, where,
           "mode " + std::to_string(routing.mode) + " is where the project has mode " +
               std::to_string(project.modes[m].number),
           "list the modes in project order");
    ValveProblem::ModeTerminals t;
    t.modeNumber = routing.mode;
    t.label.assign(p.nodeCount, ValveProblem::kJunction);
    for (int n = 0; n < p.nodeCount; ++n)
      if (p.component[n] >= 0) t.label[n] = ValveProblem::kIdle;
    t.preserved.assign(arch.lines.size(), 0);
    for (std::size_t g = 0; g < routing.groups.size(); ++g) {
      for (int c : routing.groups[g].components) {
        if (c < 0 || c >= componentCount || nodeOfComponent[c] < 0)
          fail(arch, where + "/groups/" + std::to_string(g), "group names a component the architecture lacks",
               "add the component's node or fix the group");
        t.label[nodeOfComponent[c]] = static_cast<int>(g);
      }
      for (int l : routing.groups[g].lines) {
        if (l < 0 || l >= static_cast<int>(arch.lines.size()))
          fail(arch, where + "/groups/" + std::to_string(g) + "/lines",
               "preserved line " + std::to_string(l) + " does not exist", "list existing line ids");
        t.preserved[l] = 1;
      }
    }
    p.modes.push_back(std::move(t));
  }
  return p;
}

std::vector<ValveViolation> modeViolations(const Project& project, const ValveProblem& p, int mode,
                                           const std::vector<char>& open, const std::vector<char>& branchable,
                                           bool describe) {
  const auto& label = p.modes[mode].label;
  std::vector<ValveViolation> out;
  std::vector<int> parent(p.nodeCount);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t l = 0; l < p.lineA.size(); ++l)
    if (open[l]) parent[findRoot(parent, p.lineA[l])] = findRoot(parent, p.lineB[l]);

  // Per connected part: the first group seen in it and whether a second one is there.
  std::vector<int> groupOfPart(p.nodeCount, -1);
  std::vector<char> joined(p.nodeCount, 0);
  for (int n = 0; n < p.nodeCount; ++n) {
    if (label[n] < 0) continue;
    int r = findRoot(parent, n);
    if (groupOfPart[r] < 0)
      groupOfPart[r] = label[n];
    else if (groupOfPart[r] != label[n] && !joined[r]) {
      joined[r] = 1;
      // Isolation (docs/method.md#conditions): a path from the part's first group to another group.
      const int g = groupOfPart[r];
      std::vector<int> sources;
      for (int s = 0; s < p.nodeCount; ++s)
        if (label[s] == g) sources.push_back(s);
      bool reached = false;
      auto path = zeroOneBfs(
          p, sources, [&](int v) { return label[v] >= 0 && label[v] != g; }, -1, open, branchable, &reached);
      ValveViolation v;
      v.mode = mode;
      addBranchable(path, branchable, v.branchable);
      normalize(v.branchable);
      if (describe)
        v.reason = "groups " + groupName(project, p, mode, g) + " and " + groupName(project, p, mode, label[n]) +
                   " share coolant";
      out.push_back(std::move(v));
    }
  }

  // Flow restriction (docs/method.md#conditions): an idle component on a loop inside a part that holds a group.
  for (int c = 0; c < p.nodeCount; ++c) {
    if (label[c] != ValveProblem::kIdle) continue;
    const int part = findRoot(parent, c);
    if (groupOfPart[part] < 0) continue;
    std::vector<int> ends;
    for (int l : p.incident[c])
      if (open[l]) ends.push_back(l);
    if (ends.size() != 2) continue;
    const int u = p.lineA[ends[0]] == c ? p.lineB[ends[0]] : p.lineA[ends[0]];
    const int w = p.lineA[ends[1]] == c ? p.lineB[ends[1]] : p.lineA[ends[1]];
    if (u == c || w == c) continue;  // a self-loop at a component is a structural fault, not a loop through it
    bool closes = false;
    std::vector<int> cycle = zeroOneBfs(
        p, {u}, [&](int v) { return v == w; }, c, open, branchable, &closes);
    if (!closes) continue;
    cycle.push_back(ends[0]);
    cycle.push_back(ends[1]);
    std::vector<int> onCycle = {c};
    for (int l : cycle) {
      onCycle.push_back(p.lineA[l]);
      onCycle.push_back(p.lineB[l]);
    }
    const int g = groupOfPart[part];
    bool reached = false;
    auto toGroup = zeroOneBfs(
        p, onCycle, [&](int v) { return label[v] == g; }, -1, open, branchable, &reached);
    ValveViolation v;
    v.mode = mode;
    addBranchable(cycle, branchable, v.branchable);
    addBranchable(toGroup, branchable, v.branchable);
    normalize(v.branchable);
    if (describe)
      v.reason =
          project.components[p.component[c]].id + " (idle) lies on a loop with group " + groupName(project, p, mode, g);
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace tmsarch
