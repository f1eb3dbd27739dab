#include "tests/core/enumerate/EnumerateTestSupport.h"

#include <algorithm>
#include <functional>
#include <numeric>
#include <random>
#include <set>

// Boost's isomorphism trips GCC's flow analysis inside the header.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/isomorphism.hpp>

#include "core/model/ModeAnalysis.h"

namespace tmsarch::test {

Project withModes(const Project& base, const std::vector<int>& modeNumbers) {
  Project p = base;
  p.modes.clear();
  for (int n : modeNumbers) p.modes.push_back(base.modes[base.modeIndex(n)]);
  return p;
}

Project fourComponentProject() {
  Project p;
  p.name = "four components";
  auto add = [&](const char* id, bool pumped) {
    Component c;
    c.id = id;
    c.name = id;
    c.kind = ComponentKind::HeatSource;
    if (pumped) c.pump = PumpSpec{};
    p.components.push_back(c);
  };
  add("P", true);
  add("X", false);
  add("Y", false);
  add("Q", true);
  p.pumpPriority = {"P", "Q"};
  Mode m;
  m.number = 1;
  m.name = "P serves X and Y";
  m.edges = {{0, 1}, {0, 2}};
  p.modes.push_back(m);
  return p;
}

int junctionCount(const Architecture& arch) {
  return static_cast<int>(std::count_if(arch.nodes.begin(), arch.nodes.end(),
                                        [](const ArchNode& n) { return n.kind == ArchNode::Kind::Junction; }));
}

int componentDegree(const Architecture& arch, int component) {
  int node = -1;
  for (std::size_t i = 0; i < arch.nodes.size(); ++i)
    if (arch.nodes[i].kind == ArchNode::Kind::Component && arch.nodes[i].component == component)
      node = static_cast<int>(i);
  int d = 0;
  for (const auto& l : arch.lines) d += (l.a == node) + (l.b == node);
  return d;
}

std::vector<int> junctionLineComponentSizes(const Architecture& arch) {
  const int n = static_cast<int>(arch.nodes.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> root = [&](int x) { return parent[x] == x ? x : parent[x] = root(parent[x]); };
  auto isJ = [&](int x) { return arch.nodes[x].kind == ArchNode::Kind::Junction; };
  for (const auto& l : arch.lines)
    if (isJ(l.a) && isJ(l.b)) parent[root(l.a)] = root(l.b);
  std::vector<int> count(n, 0);
  for (int x = 0; x < n; ++x)
    if (isJ(x)) ++count[root(x)];
  std::vector<int> sizes;
  for (int x = 0; x < n; ++x)
    if (count[x] > 0) sizes.push_back(count[x]);
  std::sort(sizes.begin(), sizes.end());
  return sizes;
}

namespace {

using BGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;

BGraph subdivided(const Architecture& a, std::vector<int>& colour, int components) {
  const int nodes = static_cast<int>(a.nodes.size());
  BGraph g(nodes + a.lines.size());
  colour.assign(nodes + a.lines.size(), 0);
  for (int x = 0; x < nodes; ++x)
    colour[x] = a.nodes[x].kind == ArchNode::Kind::Component ? a.nodes[x].component : components;
  for (std::size_t l = 0; l < a.lines.size(); ++l) {
    colour[nodes + l] = components + 1;
    boost::add_edge(nodes + l, a.lines[l].a, g);
    boost::add_edge(nodes + l, a.lines[l].b, g);
  }
  return g;
}

// Colour of a vertex as Boost's vertex invariant.
struct Colour {
  const std::vector<int>* colours;
  using result_type = std::size_t;
  using argument_type = BGraph::vertex_descriptor;
  std::size_t operator()(BGraph::vertex_descriptor v) const { return static_cast<std::size_t>((*colours)[v]); }
};

}  // namespace

bool boostIsomorphic(const Architecture& x, const Architecture& y) {
  if (x.nodes.size() != y.nodes.size() || x.lines.size() != y.lines.size()) return false;
  int components = 0;
  for (const auto& n : x.nodes) components = std::max(components, n.component + 1);
  for (const auto& n : y.nodes) components = std::max(components, n.component + 1);
  std::vector<int> cx, cy;
  BGraph gx = subdivided(x, cx, components), gy = subdivided(y, cy, components);
  std::vector<BGraph::vertex_descriptor> f(boost::num_vertices(gx));
  // Boost's positional overload: the named-parameter one asks the
  // invariant for a max() it does not use.
  return boost::isomorphism(gx, gy, boost::make_iterator_property_map(f.begin(), boost::get(boost::vertex_index, gx)),
                            Colour{&cx}, Colour{&cy}, static_cast<std::size_t>(components + 2),
                            boost::get(boost::vertex_index, gx), boost::get(boost::vertex_index, gy));
}

Architecture relabelled(const Architecture& arch, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Architecture out = arch;
  std::vector<int> perm(arch.nodes.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  for (std::size_t i = 0; i < arch.nodes.size(); ++i) out.nodes[perm[i]] = arch.nodes[i];
  out.lines.clear();
  for (const auto& l : arch.lines) {
    ArchLine m = l;
    m.a = perm[l.a];
    m.b = perm[l.b];
    if (rng() & 1) std::swap(m.a, m.b);
    out.lines.push_back(m);
  }
  std::shuffle(out.lines.begin(), out.lines.end(), rng);
  out.modes.clear();
  return out;
}

namespace {

// Two internally vertex-disjoint A-B paths in H (lines subdivided, so A and
// B are never adjacent): by Menger, A and B stay connected after removing
// any single other vertex.
bool hasCycleThrough(int vertices, const std::vector<std::pair<int, int>>& edges, int a, int b) {
  auto connected = [&](int removed) {
    std::vector<std::vector<int>> adj(vertices);
    for (auto [u, v] : edges) {
      if (u == removed || v == removed) continue;
      adj[u].push_back(v);
      adj[v].push_back(u);
    }
    std::vector<bool> seen(vertices, false);
    std::vector<int> stack{a};
    seen[a] = true;
    while (!stack.empty()) {
      int u = stack.back();
      stack.pop_back();
      for (int v : adj[u])
        if (!seen[v]) seen[v] = true, stack.push_back(v);
    }
    return static_cast<bool>(seen[b]);
  };
  if (!connected(-1)) return false;
  for (int v = 0; v < vertices; ++v)
    if (v != a && v != b && !connected(v)) return false;
  return true;
}

}  // namespace

std::vector<std::string> routingProblems(const Project& project, const Architecture& arch) {
  std::vector<std::string> problems;
  const auto analyses = analyzeModes(project);
  const int nodes = static_cast<int>(arch.nodes.size());
  std::vector<int> nodeOf(project.components.size(), -1);
  for (int x = 0; x < nodes; ++x)
    if (arch.nodes[x].kind == ArchNode::Kind::Component) nodeOf[arch.nodes[x].component] = x;
  if (arch.modes.size() != project.modes.size()) problems.push_back("mode count");
  for (std::size_t m = 0; m < arch.modes.size() && m < project.modes.size(); ++m) {
    const auto& routing = arch.modes[m];
    const auto& analysis = analyses[m];
    const std::string where = arch.id + " mode " + std::to_string(routing.mode);
    if (routing.mode != project.modes[m].number) problems.push_back(where + ": wrong mode number");
    if (routing.groups.size() != analysis.groups.size()) {
      problems.push_back(where + ": group count");
      continue;
    }
    std::vector<int> nodeGroup(nodes, -1);
    for (std::size_t g = 0; g < routing.groups.size(); ++g) {
      const auto& gr = routing.groups[g];
      if (gr.components != analysis.groups[g].components) problems.push_back(where + ": group components");
      if (gr.pump != analysis.groups[g].drivingPump) problems.push_back(where + ": pump");
      if (!std::is_sorted(gr.lines.begin(), gr.lines.end())) problems.push_back(where + ": lines unsorted");
      for (int l : gr.lines) {
        if (l < 0 || l >= static_cast<int>(arch.lines.size())) {
          problems.push_back(where + ": bad line id");
          continue;
        }
        for (int end : {arch.lines[l].a, arch.lines[l].b}) {
          if (arch.nodes[end].kind == ArchNode::Kind::Component &&
              !std::binary_search(gr.components.begin(), gr.components.end(), arch.nodes[end].component))
            problems.push_back(where + ": preserved line touches a foreign component");
          if (nodeGroup[end] >= 0 && nodeGroup[end] != static_cast<int>(g))
            problems.push_back(where + ": groups share node " + std::to_string(end));
          nodeGroup[end] = static_cast<int>(g);
        }
      }
      for (int e : analysis.groups[g].edges) {
        const auto& edge = project.modes[m].edges[e];
        if (gr.pump != edge.from && gr.pump != edge.to) problems.push_back(where + ": pump not on edge");
        const auto& allowed = analysis.allowed[e];
        std::vector<std::pair<int, int>> sub;
        for (int l : gr.lines) {
          if (l < 0 || l >= static_cast<int>(arch.lines.size())) continue;
          bool ok = true;
          for (int end : {arch.lines[l].a, arch.lines[l].b})
            if (arch.nodes[end].kind == ArchNode::Kind::Component &&
                !std::binary_search(allowed.begin(), allowed.end(), arch.nodes[end].component))
              ok = false;
          if (!ok) continue;
          sub.push_back({arch.lines[l].a, nodes + l});
          sub.push_back({arch.lines[l].b, nodes + l});
        }
        if (!hasCycleThrough(nodes + static_cast<int>(arch.lines.size()), sub, nodeOf[edge.from], nodeOf[edge.to]))
          problems.push_back(where + ": no admissible cycle for " + project.components[edge.from].id + "->" +
                             project.components[edge.to].id);
      }
    }
  }
  return problems;
}

}  // namespace tmsarch::test

#pragma GCC diagnostic pop
