#include "core/enumerate/CycleSearch.h"

#include <algorithm>
#include <array>
#include <bit>
#include <map>

namespace tmsarch {
namespace {

constexpr int kNewLineCost = 1 << 12;  // exceeds any cycle of existing lines (<= 64 lines + 64 links)
constexpr int kInf = 1 << 29;

// Residual network of the two-path flow; arcs come in pairs (e, e ^ 1).
struct FlowNetwork {
  struct Arc {
    int to, cap, cost;
  };
  std::vector<Arc> arcs;
  std::vector<std::vector<int>> out;

  explicit FlowNetwork(int nodes) : out(nodes) { arcs.reserve(1024); }
  int add(int from, int to, int cost) {
    out[from].push_back(static_cast<int>(arcs.size()));
    arcs.push_back({to, 1, cost});
    out[to].push_back(static_cast<int>(arcs.size()));
    arcs.push_back({from, 0, -cost});
    return static_cast<int>(arcs.size()) - 2;
  }

  // One shortest augmenting path by Bellman-Ford (residual costs may be
  // negative after the first unit); false when the sink is unreachable.
  bool augment(int source, int sink) {
    const int n = static_cast<int>(out.size());
    std::vector<int> dist(n, kInf), via(n, -1);
    dist[source] = 0;
    for (int round = 0; round < n; ++round) {
      bool changed = false;
      for (int u = 0; u < n; ++u) {
        if (dist[u] == kInf) continue;
        for (int e : out[u]) {
          const Arc& arc = arcs[e];
          if (arc.cap > 0 && dist[u] + arc.cost < dist[arc.to]) {
            dist[arc.to] = dist[u] + arc.cost;
            via[arc.to] = e;
            changed = true;
          }
        }
      }
      if (!changed) break;
    }
    if (dist[sink] == kInf) return false;
    for (int v = sink; v != source; v = arcs[via[v] ^ 1].to) {
      arcs[via[v]].cap -= 1;
      arcs[via[v] ^ 1].cap += 1;
    }
    return true;
  }
};

void finishCycle(const PortGraph& graph, PortCycle& cycle) {
  const auto& js = cycle.junctions;
  const int n = static_cast<int>(js.size());
  for (int i = 0; i < n; ++i) {
    int u = js[i], v = js[(i + 1) % n];
    if (PortGraph::componentOf(u) == PortGraph::componentOf(v)) {
      cycle.components |= std::uint64_t{1} << PortGraph::componentOf(u);
      cycle.length += 2;
    } else {
      cycle.lines.push_back(lineCode(u, v));
      if (!graph.hasLine(u, v)) cycle.newLines.push_back(lineCode(u, v));
      cycle.length += 1;
    }
  }
  std::sort(cycle.lines.begin(), cycle.lines.end());
  std::sort(cycle.newLines.begin(), cycle.newLines.end());
}

// Depth-first enumeration of the cycles of minimumAugmentations().
class AugmentationWalk {
 public:
  AugmentationWalk(const PortGraph& graph, const CycleQuery& q, int count)
      : graph_(graph), q_(q), count_(count), end_(PortGraph::portA(q.a)) {}

  std::vector<PortCycle> run() {
    const int start = PortGraph::portB(q_.a);
    if (!((q_.junctions >> start) & 1) || !((q_.junctions >> end_) & 1)) return {};
    path_.push_back(start);
    walk(start, std::uint64_t{1} << start, false);
    std::vector<PortCycle> out;
    out.reserve(best_.size());
    for (auto& [key, cycle] : best_) out.push_back(std::move(cycle));
    return out;
  }

 private:
  void record(int length) {
    PortCycle c;
    c.junctions = path_;
    std::vector<int> key(newLines_.begin(), newLines_.end());
    std::sort(key.begin(), key.end());
    auto it = best_.find(key);
    if (it != best_.end() && it->second.length <= length) return;
    finishCycle(graph_, c);
    best_[key] = std::move(c);
  }

  void walk(int u, std::uint64_t visited, bool passedB) {
    const int cu = PortGraph::componentOf(u);
    const int p = PortGraph::partner(u);
    const bool atB = cu == q_.b;
    // Passing the component at u: B must be passed, other allowed ones may be.
    if ((atB && !passedB) || (!atB && ((q_.passThrough >> cu) & 1))) {
      if (!((visited >> p) & 1) && ((q_.junctions >> p) & 1)) {
        path_.push_back(p);
        length_ += 2;
        walk(p, visited | (std::uint64_t{1} << p), passedB || atB);
        length_ -= 2;
        path_.pop_back();
      }
      if (atB) return;  // entering B's port without passing B cannot close the cycle
    }
    const std::uint64_t free = q_.junctions & ~visited;
    const std::uint64_t existing = graph_.neighbours(u) & free;
    for (std::uint64_t m = existing; m; m &= m - 1) step(std::countr_zero(m), visited, passedB, false);
    if (static_cast<int>(newLines_.size()) < count_) {
      std::uint64_t candidates = free & ~graph_.neighbours(u) & ~(std::uint64_t{1} << p);
      for (std::uint64_t m = candidates; m; m &= m - 1) step(std::countr_zero(m), visited, passedB, true);
    }
  }

  void step(int v, std::uint64_t visited, bool passedB, bool isNew) {
    const int u = path_.back();
    if (isNew) newLines_.push_back(lineCode(u, v));
    length_ += 1;
    if (v == end_) {
      if (passedB && static_cast<int>(newLines_.size()) == count_) {
        path_.push_back(v);
        record(length_ + 2);  // + the two links of A (closing A.a -> A.b)
        path_.pop_back();
      }
    } else {
      path_.push_back(v);
      walk(v, visited | (std::uint64_t{1} << v), passedB);
      path_.pop_back();
    }
    length_ -= 1;
    if (isNew) newLines_.pop_back();
  }

  const PortGraph& graph_;
  const CycleQuery& q_;
  const int count_;
  const int end_;
  std::vector<int> path_;
  std::vector<int> newLines_;
  int length_ = 0;
  std::map<std::vector<int>, PortCycle> best_;
};

}  // namespace

std::optional<PortCycle> cheapestCycle(const PortGraph& graph, const CycleQuery& q) {
  std::array<int, 64> index;
  index.fill(-1);
  std::vector<int> junctions;
  for (std::uint64_t m = q.junctions; m; m &= m - 1) {
    int j = std::countr_zero(m);
    index[j] = static_cast<int>(junctions.size());
    junctions.push_back(j);
  }
  const int k = static_cast<int>(junctions.size());
  const int source = 2 * k, sink = 2 * k + 1;
  auto in = [&](int j) { return 2 * index[j]; };
  auto out = [&](int j) { return 2 * index[j] + 1; };
  const int aa = PortGraph::portA(q.a), ab = PortGraph::portB(q.a);
  const int ba = PortGraph::portA(q.b), bb = PortGraph::portB(q.b);
  if (index[aa] < 0 || index[ab] < 0 || index[ba] < 0 || index[bb] < 0 || q.a == q.b) return std::nullopt;

  FlowNetwork net(2 * k + 2);
  for (int j : junctions) net.add(in(j), out(j), 0);
  net.add(source, in(aa), 0);
  net.add(source, in(ab), 0);
  net.add(out(ba), sink, 0);
  net.add(out(bb), sink, 0);
  for (int x = 0; x < k; ++x) {
    const int u = junctions[x];
    for (int y = x + 1; y < k; ++y) {
      const int v = junctions[y];
      if (PortGraph::componentOf(u) == PortGraph::componentOf(v)) {
        const int c = PortGraph::componentOf(u);
        if ((q.passThrough >> c) & 1) {
          net.add(out(u), in(v), 2);
          net.add(out(v), in(u), 2);
        }
        continue;
      }
      const int cost = graph.hasLine(u, v) ? 1 : kNewLineCost;
      net.add(out(u), in(v), cost);
      net.add(out(v), in(u), cost);
    }
  }
  if (!net.augment(source, sink) || !net.augment(source, sink)) return std::nullopt;

  // Follow the two units from A's ports to B's ports.
  auto follow = [&](int startJunction) {
    std::vector<int> path{startJunction};
    int node = out(startJunction);
    while (node != sink) {
      int next = -1;
      for (int e : net.out[node]) {
        if ((e & 1) == 0 && net.arcs[e].cap == 0) {
          next = net.arcs[e].to;
          break;
        }
      }
      if (next == sink) break;
      const int j = junctions[next / 2];
      path.push_back(j);
      node = out(j);
    }
    return path;
  };
  std::vector<int> fromB = follow(ab);  // A.b ... B.y
  std::vector<int> fromA = follow(aa);  // A.a ... B.y'
  PortCycle cycle;
  cycle.junctions = fromB;
  cycle.junctions.insert(cycle.junctions.end(), fromA.rbegin(), fromA.rend());
  finishCycle(graph, cycle);
  return cycle;
}

std::vector<PortCycle> minimumAugmentations(const PortGraph& graph, const CycleQuery& query, int count) {
  AugmentationWalk walk(graph, query, count);
  return walk.run();
}

}  // namespace tmsarch
