#include "core/plant/PlantBuilder.h"

#include <algorithm>
#include <deque>
#include <limits>

#include "core/model/Diagnostic.h"
#include "core/plant/NumberedLabel.h"
#include "core/valves/ArchitectureComplexity.h"

namespace tmsarch {
namespace {

constexpr double kConnectorLength_m = 0.05;  // short piece joining decomposed junction pieces

[[noreturn]] void fail(const Architecture& arch, const std::string& where, const std::string& message,
                       const std::string& fix) {
  throw InputError(
      Diagnostic{"<architecture " + (arch.id.empty() ? std::string("?") : arch.id) + ">", where, message, fix});
}

// Incident lines per node in line order (a self-loop twice).
std::vector<std::vector<int>> incidentLines(const Architecture& arch) {
  std::vector<std::vector<int>> incident(arch.nodes.size());
  for (std::size_t l = 0; l < arch.lines.size(); ++l) {
    const ArchLine& line = arch.lines[l];
    if (line.a < 0 || line.a >= static_cast<int>(arch.nodes.size()) || line.b < 0 ||
        line.b >= static_cast<int>(arch.nodes.size()))
      fail(arch, "/lines/" + std::to_string(l), "line joins a node that does not exist", "join two listed nodes");
    incident[line.a].push_back(static_cast<int>(l));
    incident[line.b].push_back(static_cast<int>(l));
  }
  return incident;
}

// Orientation of the arch lines (true: a -> b): along the circulation of the
// driving pump in the first mode whose preserved loops hold the line. The
// potential phi = d_out - d_in (line distance from the pump's outlet side
// minus distance to its inlet side, in the group's preserved lines) rises
// along a loop, so each line points from lower to higher phi.
std::vector<char> orientLines(const Architecture& arch, const std::vector<std::vector<int>>& incident,
                              const std::vector<int>& nodeOfComponent) {
  std::vector<char> forward(arch.lines.size(), 1), decided(arch.lines.size(), 0);
  const int inf = std::numeric_limits<int>::max() / 4;
  for (const ModeRouting& routing : arch.modes)
    for (const GroupRouting& group : routing.groups) {
      if (group.pump < 0 || group.pump >= static_cast<int>(nodeOfComponent.size())) continue;
      const int pumpNode = nodeOfComponent[group.pump];
      if (pumpNode < 0 || incident[pumpNode].size() != 2) continue;
      std::vector<char> inGroup(arch.lines.size(), 0);
      for (int l : group.lines)
        if (l >= 0 && l < static_cast<int>(arch.lines.size())) inGroup[l] = 1;
      const int inletLine = incident[pumpNode][0], outletLine = incident[pumpNode][1];
      auto other = [&](int l, int n) { return arch.lines[l].a == n ? arch.lines[l].b : arch.lines[l].a; };
      auto bfs = [&](int start) {
        std::vector<int> dist(arch.nodes.size(), inf);
        std::deque<int> queue{start};
        dist[start] = 1;
        while (!queue.empty()) {
          int u = queue.front();
          queue.pop_front();
          for (int l : incident[u]) {
            if (!inGroup[l]) continue;
            int v = other(l, u);
            if (v == pumpNode || dist[v] != inf) continue;
            dist[v] = dist[u] + 1;
            queue.push_back(v);
          }
        }
        return dist;
      };
      const auto dOut = bfs(other(outletLine, pumpNode));
      const auto dIn = bfs(other(inletLine, pumpNode));
      auto phi = [&](int n) { return static_cast<long>(dOut[n]) - dIn[n]; };
      for (int l : group.lines) {
        if (l < 0 || l >= static_cast<int>(arch.lines.size()) || decided[l]) continue;
        const ArchLine& line = arch.lines[l];
        if (l == outletLine || l == inletLine) {
          // Out of the pump's port b, into its port a.
          forward[l] = (l == outletLine) == (line.a == pumpNode);
          decided[l] = 1;
          continue;
        }
        if (line.a == pumpNode || line.b == pumpNode) continue;
        if (phi(line.a) == phi(line.b)) continue;
        forward[l] = phi(line.a) < phi(line.b);
        decided[l] = 1;
      }
    }
  return forward;
}

class PlantAssembler {
 public:
  PlantAssembler(const Project& project, const Architecture& arch) : project_(project), arch_(arch) {}

  PlantNetwork build() {
    const auto incident = incidentLines(arch_);
    const int componentCount = static_cast<int>(project_.components.size());
    std::vector<int> nodeOfComponent(componentCount, -1);
    for (std::size_t n = 0; n < arch_.nodes.size(); ++n) {
      const ArchNode& node = arch_.nodes[n];
      if (node.kind != ArchNode::Kind::Component) continue;
      const std::string where = "/nodes/" + std::to_string(n);
      if (node.component < 0 || node.component >= componentCount)
        fail(arch_, where, "node refers to an unknown component", "use a component of the project's library");
      if (nodeOfComponent[node.component] >= 0)
        fail(arch_, where, "component " + project_.components[node.component].id + " appears twice",
             "keep one node per component");
      nodeOfComponent[node.component] = static_cast<int>(n);
      if (incident[n].size() != 2)
        fail(arch_, where,
             "component " + project_.components[node.component].id + " has " + std::to_string(incident[n].size()) +
                 " lines",
             "join each component by exactly two lines, one per port");
      if (incident[n][0] == incident[n][1])
        fail(arch_, where, "component " + project_.components[node.component].id + " is joined to itself",
             "join its two ports to other nodes");
    }

    // Each line end gets the plant node it attaches to.
    lineEnd_.assign(arch_.lines.size(), {-1, -1});
    pumpElement_.assign(project_.components.size(), -1);
    valveElementOfLine_.assign(arch_.lines.size(), -1);
    int junctionNumber = 0;
    for (std::size_t n = 0; n < arch_.nodes.size(); ++n) {
      const ArchNode& node = arch_.nodes[n];
      if (node.kind == ArchNode::Kind::Component)
        addComponent(static_cast<int>(n), incident[n]);
      else
        addJunction(static_cast<int>(n), ++junctionNumber, incident[n]);
    }
    const auto forward = orientLines(arch_, incident, nodeOfComponent);
    int valveNumber = 0;
    for (std::size_t l = 0; l < arch_.lines.size(); ++l) addLine(static_cast<int>(l), forward[l], valveNumber);

    for (std::size_t m = 0; m < arch_.modes.size(); ++m) addMode(arch_.modes[m]);
    plant_.complexity = architectureComplexity(project_, arch_);
    return std::move(plant_);
  }

 private:
  int addNode(PlantNodeKind kind, int archNode, std::string label) {
    plant_.nodes.push_back(PlantNode{kind, archNode, std::move(label)});
    return static_cast<int>(plant_.nodes.size()) - 1;
  }
  int addElement(PlantElement e) {
    plant_.elements.push_back(std::move(e));
    return static_cast<int>(plant_.elements.size()) - 1;
  }
  void attach(int line, int archNode, int plantNode) {
    auto& ends = lineEnd_[line];
    // Ends are filled in line order; a self-loop's second visit takes the b end.
    if (arch_.lines[line].a == archNode && ends.first < 0)
      ends.first = plantNode;
    else
      ends.second = plantNode;
  }

  // Port a (first incident line) -> component -> port b, with the pump in
  // series on the library's side, pushing a -> b.
  void addComponent(int archNode, const std::vector<int>& lines) {
    const int c = arch_.nodes[archNode].component;
    const Component& component = project_.components[c];
    const int portA = addNode(PlantNodeKind::ComponentPort, archNode, component.id + ".a");
    const int portB = addNode(PlantNodeKind::ComponentPort, archNode, component.id + ".b");
    attach(lines[0], archNode, portA);
    attach(lines[1], archNode, portB);
    PlantElement device{ElementKind::Component, portA, portB, c, -1, 0, 0, component.id};
    if (component.pump) {
      const int joint = addNode(PlantNodeKind::Joint, -1, component.id + ".pump");
      PlantElement pump{ElementKind::Pump, -1, -1, c, -1, 0, 0, "P:" + component.id};
      if (component.pump->side == PumpSide::Inlet) {
        pump.from = portA, pump.to = joint;
        device.from = joint;
      } else {
        device.to = joint;
        pump.from = joint, pump.to = portB;
      }
      addElement(device);
      pumpElement_[c] = addElement(pump);
      return;
    }
    addElement(device);
  }

  // Junction pieces (docs/method.md#plant): a chain of pieces (the T first, then crosses) joined by
  // connectors; the junction's lines take the free ports in line order. Each
  // branch of a piece carries half the piece's loss coefficient, so a flow
  // through the piece sees its full K.
  void addJunction(int archNode, int number, const std::vector<int>& lines) {
    const int degree = static_cast<int>(lines.size());
    if (degree == 0) return;
    if (degree <= 2) {
      // A junction the reduction would remove: a plain joint between lines in series.
      const int joint = addNode(PlantNodeKind::Joint, archNode, numberedLabel("J", number));
      for (int l : lines) attach(l, archNode, joint);
      return;
    }
    const JunctionPieces pieces = junctionPieces(degree);
    std::vector<int> pieceNodes, freePorts;
    for (int k = 0; k < pieces.tees + pieces.crosses; ++k) {
      const bool tee = k < pieces.tees;
      const int node = tee ? addNode(PlantNodeKind::TJunction, archNode, numberedLabel("T", ++tees_))
                           : addNode(PlantNodeKind::CrossJunction, archNode, numberedLabel("X", ++crosses_));
      pieceNodes.push_back(node);
      const int connectors = (pieces.tees + pieces.crosses == 1)                 ? 0
                             : (k == 0 || k == pieces.tees + pieces.crosses - 1) ? 1
                                                                                 : 2;
      for (int p = 0; p < (tee ? 3 : 4) - connectors; ++p) freePorts.push_back(node);
    }
    for (std::size_t k = 0; k + 1 < pieceNodes.size(); ++k) {
      PlantElement connector{
          ElementKind::Connector,           pieceNodes[k], pieceNodes[k + 1], -1, -1, kConnectorLength_m, 0,
          numberedLabel("C", ++connectors_)};
      connector.fittingK = halfK(pieceNodes[k]) + halfK(pieceNodes[k + 1]);
      addElement(connector);
    }
    for (std::size_t i = 0; i < lines.size(); ++i) attach(lines[i], archNode, freePorts[i]);
  }

  double halfK(int plantNode) const {
    switch (plant_.nodes[plantNode].kind) {
      case PlantNodeKind::TJunction: return 0.5 * project_.parameters.losses.t_junction;
      case PlantNodeKind::CrossJunction: return 0.5 * project_.parameters.losses.cross_junction;
      default: return 0;
    }
  }

  void addLine(int l, bool forward, int& valveNumber) {
    const ArchLine& line = arch_.lines[l];
    int from = lineEnd_[l].first, to = lineEnd_[l].second;
    if (!forward) std::swap(from, to);
    PlantElement pipe{ElementKind::Line,    from, to, -1, l, line.length_m, halfK(from) + halfK(to),
                      numberedLabel("L", l)};
    if (!line.valve) {
      addElement(pipe);
      return;
    }
    const int joint = addNode(PlantNodeKind::Joint, -1, numberedLabel("V", valveNumber + 1) + ".in");
    pipe.to = joint;
    addElement(pipe);
    valveElementOfLine_[l] =
        addElement(PlantElement{ElementKind::Valve, joint, to, -1, l, 0, 0, numberedLabel("V", ++valveNumber)});
  }

  void addMode(const ModeRouting& routing) {
    PlantMode mode;
    mode.mode = routing.mode;
    mode.open.assign(plant_.elements.size(), true);
    for (int l : routing.closedValves)
      if (l >= 0 && l < static_cast<int>(arch_.lines.size()) && valveElementOfLine_[l] >= 0)
        mode.open[valveElementOfLine_[l]] = false;
    mode.groupOfComponent.assign(project_.components.size(), -1);
    for (std::size_t g = 0; g < routing.groups.size(); ++g) {
      const GroupRouting& group = routing.groups[g];
      for (int c : group.components)
        if (c >= 0 && c < static_cast<int>(project_.components.size())) mode.groupOfComponent[c] = static_cast<int>(g);
      if (group.pump >= 0 && group.pump < static_cast<int>(project_.components.size()) && pumpElement_[group.pump] >= 0)
        mode.activePumps.push_back(pumpElement_[group.pump]);
    }
    plant_.modes.push_back(std::move(mode));
  }

  const Project& project_;
  const Architecture& arch_;
  PlantNetwork plant_;
  std::vector<std::pair<int, int>> lineEnd_;
  std::vector<int> pumpElement_;
  std::vector<int> valveElementOfLine_;
  int tees_ = 0, crosses_ = 0, connectors_ = 0;
};

}  // namespace

PlantNetwork buildPlant(const Project& project, const Architecture& arch) {
  return PlantAssembler(project, arch).build();
}

}  // namespace tmsarch
