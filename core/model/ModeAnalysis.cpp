#include "core/model/ModeAnalysis.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "core/model/Project.h"

namespace tmsarch {
namespace {

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

std::vector<std::string> idsOf(const Project& project, const std::vector<int>& components) {
  std::vector<std::string> ids;
  for (int c : components) ids.push_back(project.components[c].id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

// Rank of a component in the pump priority order; components not listed come
// after all listed ones, in library order.
int pumpRank(const Project& project, int component) {
  const auto& prio = project.pumpPriority;
  auto it = std::find(prio.begin(), prio.end(), project.components[component].id);
  if (it != prio.end()) return static_cast<int>(it - prio.begin());
  return static_cast<int>(prio.size()) + component;
}

}  // namespace

ModeAnalysis analyzeMode(const Project& project, int modeIndex, std::vector<Diagnostic>* problems,
                         const std::string& file) {
  if (modeIndex < 0 || modeIndex >= static_cast<int>(project.modes.size()))
    throw std::out_of_range("analyzeMode: mode index " + std::to_string(modeIndex) + " of " +
                            std::to_string(project.modes.size()) + " modes");
  const Mode& mode = project.modes[modeIndex];
  const int n = static_cast<int>(project.components.size());
  const std::string modePointer = "/modes/" + std::to_string(modeIndex);

  ModeAnalysis out;
  out.modeIndex = modeIndex;

  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<bool> touched(n, false);
  std::vector<std::vector<int>> neighbours(n);
  for (const auto& e : mode.edges) {
    if (e.from < 0 || e.from >= n || e.to < 0 || e.to >= n) continue;  // reported by the validator
    touched[e.from] = touched[e.to] = true;
    parent[findRoot(parent, e.from)] = findRoot(parent, e.to);
    neighbours[e.from].push_back(e.to);
    neighbours[e.to].push_back(e.from);
  }

  std::vector<int> rootToGroup(n, -1);
  for (int c = 0; c < n; ++c) {
    if (!touched[c]) continue;
    int r = findRoot(parent, c);
    if (rootToGroup[r] < 0) {
      rootToGroup[r] = static_cast<int>(out.groups.size());
      out.groups.emplace_back();
    }
    out.groups[rootToGroup[r]].components.push_back(c);
  }
  for (std::size_t e = 0; e < mode.edges.size(); ++e) {
    const auto& edge = mode.edges[e];
    if (edge.from < 0 || edge.from >= n || edge.to < 0 || edge.to >= n) continue;
    out.groups[rootToGroup[findRoot(parent, edge.from)]].edges.push_back(static_cast<int>(e));
  }

  // docs/method.md#modes-and-groups: larger groups first, then by their component ids.
  std::stable_sort(out.groups.begin(), out.groups.end(), [&](const Group& x, const Group& y) {
    if (x.components.size() != y.components.size()) return x.components.size() > y.components.size();
    return idsOf(project, x.components) < idsOf(project, y.components);
  });

  out.groupOf.assign(n, -1);
  for (std::size_t g = 0; g < out.groups.size(); ++g)
    for (int c : out.groups[g].components) out.groupOf[c] = static_cast<int>(g);
  for (int c = 0; c < n; ++c)
    if (out.groupOf[c] < 0) out.idle.push_back(c);

  out.allowed.resize(mode.edges.size());
  for (std::size_t e = 0; e < mode.edges.size(); ++e) {
    const auto& edge = mode.edges[e];
    if (edge.from < 0 || edge.from >= n || edge.to < 0 || edge.to >= n) continue;
    auto& allowed = out.allowed[e];
    allowed = {edge.from, edge.to};
    allowed.insert(allowed.end(), neighbours[edge.from].begin(), neighbours[edge.from].end());
    allowed.insert(allowed.end(), neighbours[edge.to].begin(), neighbours[edge.to].end());
    std::sort(allowed.begin(), allowed.end());
    allowed.erase(std::unique(allowed.begin(), allowed.end()), allowed.end());
  }

  for (auto& group : out.groups) {
    std::vector<int> candidates;
    bool anyPumped = false;
    for (int c : group.components) {
      if (!project.components[c].pump) continue;
      anyPumped = true;
      bool onEveryEdge = std::all_of(group.edges.begin(), group.edges.end(),
                                     [&](int e) { return mode.edges[e].from == c || mode.edges[e].to == c; });
      if (onEveryEdge) candidates.push_back(c);
    }
    if (candidates.empty()) {
      if (problems) {
        std::string members;
        for (const auto& id : idsOf(project, group.components)) members += (members.empty() ? "" : ", ") + id;
        Diagnostic d{file, modePointer + "/edges",
                     "mode " + std::to_string(mode.number) + ": group {" + members + "} " +
                         (anyPumped ? "has no pumped component that is an end of every one of its heat transfers"
                                    : "has no pumped component"),
                     anyPumped ? "route every heat transfer of the group through one pumped component (its hub), "
                                 "or split the group"
                               : "give one component of the group a pump in the component library, or add a "
                                 "heat transfer to a pumped component"};
        problems->push_back(std::move(d));
      }
      continue;
    }
    group.drivingPump = *std::min_element(candidates.begin(), candidates.end(),
                                          [&](int x, int y) { return pumpRank(project, x) < pumpRank(project, y); });
  }
  return out;
}

std::vector<ModeAnalysis> analyzeModes(const Project& project, const std::string& file) {
  std::vector<Diagnostic> problems;
  std::vector<ModeAnalysis> out;
  for (std::size_t m = 0; m < project.modes.size(); ++m)
    out.push_back(analyzeMode(project, static_cast<int>(m), &problems, file));
  if (!problems.empty()) throw InputError(std::move(problems));
  return out;
}

}  // namespace tmsarch
