#include "core/enumerate/Reduction.h"

#include <algorithm>
#include <bit>
#include <map>

namespace tmsarch {

int tPiecesOfDegree(int degree) {
  return degree >= 3 ? (degree - 2) % 2 : 0;
}
int crossPiecesOfDegree(int degree) {
  return degree >= 3 ? (degree - 2) / 2 : 0;
}

namespace {

// The port graph as an edge list over nodes 0..n-1 (components) and
// n..3n-1 (junction j is node n + j).
struct EdgeList {
  struct E {
    int u, v;
    int code;  // line code, or -1 - c for the link of component c at that port
  };
  std::vector<E> edges;
  std::vector<std::vector<int>> incident;
  std::vector<bool> alive;
};

}  // namespace

namespace {

Architecture reduce(const Project& project, const std::vector<ModeAnalysis>* analyses, const PortGraph& graph,
                    const std::vector<PortModeRouting>* routings) {
  const int n = graph.components();
  const int nodes = 3 * n;
  EdgeList g;
  g.incident.resize(nodes);
  auto add = [&](int u, int v, int code) {
    g.incident[u].push_back(static_cast<int>(g.edges.size()));
    g.incident[v].push_back(static_cast<int>(g.edges.size()));
    g.edges.push_back({u, v, code});
    g.alive.push_back(true);
  };
  for (int c = 0; c < n; ++c) {
    add(c, n + PortGraph::portA(c), -1 - c);
    add(c, n + PortGraph::portB(c), -1 - c);
  }
  for (int u = 0; u < graph.junctions(); ++u)
    for (std::uint64_t m = graph.neighbours(u) & ~((std::uint64_t{2} << u) - 1); m; m &= m - 1) {
      int v = std::countr_zero(m);
      add(n + u, n + v, lineCode(u, v));
    }

  auto degree = [&](int node) {
    int d = 0;
    for (int e : g.incident[node]) d += g.alive[e] ? 1 : 0;
    return d;
  };
  // Drop dangling junctions (degree <= 1) until none is left.
  std::vector<bool> nodeAlive(nodes, true);
  for (bool changed = true; changed;) {
    changed = false;
    for (int x = n; x < nodes; ++x) {
      if (!nodeAlive[x] || degree(x) > 1) continue;
      nodeAlive[x] = false;
      for (int e : g.incident[x]) g.alive[e] = false;
      changed = true;
    }
  }

  Architecture arch;
  std::vector<int> reducedId(nodes, -1);
  for (int c = 0; c < n; ++c) {
    reducedId[c] = static_cast<int>(arch.nodes.size());
    arch.nodes.push_back({ArchNode::Kind::Component, c});
  }
  for (int x = n; x < nodes; ++x) {
    if (!nodeAlive[x] || degree(x) == 2) continue;
    reducedId[x] = static_cast<int>(arch.nodes.size());
    arch.nodes.push_back({ArchNode::Kind::Junction, -1});
  }

  // Walk every chain from a kept node through degree-2 junctions.
  struct Chain {
    int a, b;
    std::vector<int> edges;  // indices into g.edges
    int key;                 // sort key: lowest port junction touched
  };
  std::vector<Chain> chains;
  std::vector<bool> used(g.edges.size(), false);
  for (int start = 0; start < nodes; ++start) {
    if (reducedId[start] < 0) continue;
    for (int e0 : g.incident[start]) {
      if (!g.alive[e0] || used[e0]) continue;
      Chain chain{reducedId[start], -1, {}, 1 << 30};
      int at = start, e = e0;
      while (true) {
        used[e] = true;
        const auto& edge = g.edges[e];
        chain.edges.push_back(e);
        for (int end : {edge.u, edge.v})
          if (end >= n) chain.key = std::min(chain.key, end - n);
        at = edge.u == at ? edge.v : edge.u;
        if (reducedId[at] >= 0) break;
        int next = -1;
        for (int f : g.incident[at])
          if (g.alive[f] && f != e) next = f;
        e = next;
      }
      chain.b = reducedId[at];
      chains.push_back(std::move(chain));
    }
  }
  std::sort(chains.begin(), chains.end(), [](const Chain& x, const Chain& y) {
    if (x.key != y.key) return x.key < y.key;
    return x.edges < y.edges;
  });

  const double unit = project.parameters.lines.length_m;
  std::vector<int> chainOfEdge(g.edges.size(), -1);
  std::map<int, int> chainOfCode;
  for (std::size_t i = 0; i < chains.size(); ++i) {
    ArchLine line;
    line.a = chains[i].a;
    line.b = chains[i].b;
    int junctionLines = 0;
    for (int e : chains[i].edges) {
      chainOfEdge[e] = static_cast<int>(i);
      if (g.edges[e].code >= 0) {
        ++junctionLines;
        chainOfCode[g.edges[e].code] = static_cast<int>(i);
      }
    }
    line.length_m = unit * std::max(1, junctionLines);
    arch.lines.push_back(line);
  }

  if (!analyses || !routings) return arch;
  for (const auto& analysis : *analyses) {
    ModeRouting mode;
    mode.mode = project.modes[analysis.modeIndex].number;
    const PortModeRouting* routing = nullptr;
    for (const auto& r : *routings)
      if (r.modeIndex == analysis.modeIndex) routing = &r;
    for (std::size_t gi = 0; gi < analysis.groups.size(); ++gi) {
      GroupRouting group;
      group.components = analysis.groups[gi].components;
      group.pump = analysis.groups[gi].drivingPump;
      if (routing && gi < routing->groups.size()) {
        const auto& pg = routing->groups[gi];
        for (int code : pg.lines) {
          auto it = chainOfCode.find(code);
          if (it != chainOfCode.end()) group.lines.push_back(it->second);
        }
        for (int c = 0; c < n; ++c) {
          if (!((pg.components >> c) & 1)) continue;
          for (int e : {2 * c, 2 * c + 1})
            if (chainOfEdge[e] >= 0) group.lines.push_back(chainOfEdge[e]);
        }
        std::sort(group.lines.begin(), group.lines.end());
        group.lines.erase(std::unique(group.lines.begin(), group.lines.end()), group.lines.end());
      }
      mode.groups.push_back(std::move(group));
    }
    arch.modes.push_back(std::move(mode));
  }

  Complexity& k = arch.complexity;
  std::vector<int> reducedDegree(arch.nodes.size(), 0);
  for (const auto& line : arch.lines) {
    ++reducedDegree[line.a];
    ++reducedDegree[line.b];
    k.totalLineLength_m += line.length_m;
  }
  k.lines = static_cast<int>(arch.lines.size());
  for (std::size_t x = 0; x < arch.nodes.size(); ++x) {
    if (arch.nodes[x].kind != ArchNode::Kind::Junction) continue;
    k.tJunctions += tPiecesOfDegree(reducedDegree[x]);
    k.crossJunctions += crossPiecesOfDegree(reducedDegree[x]);
  }
  k.factor = k.valves + k.tJunctions + k.crossJunctions;
  k.inlineValvesAfterMerge = k.valves;
  k.multiwayFactor = k.factor;
  return arch;
}

}  // namespace

Architecture reduceArchitecture(const Project& project, const std::vector<ModeAnalysis>& analyses,
                                const PortGraph& graph, const std::vector<PortModeRouting>& routings) {
  return reduce(project, &analyses, graph, &routings);
}

Architecture reduceGraphOnly(const Project& project, const PortGraph& graph) {
  return reduce(project, nullptr, graph, nullptr);
}

}  // namespace tmsarch
