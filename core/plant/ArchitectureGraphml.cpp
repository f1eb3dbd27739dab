#include "core/plant/ArchitectureGraphml.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "core/model/ArchitectureFile.h"
#include "core/model/ComponentKinds.h"
#include "core/plant/GroupComponentSet.h"
#include "core/plant/NumberedLabel.h"

namespace tmsarch {
namespace {

std::string xmlEscaped(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string data(const std::string& key, const std::string& value) {
  return "<data key=\"" + key + "\">" + xmlEscaped(value) + "</data>";
}

std::string boolText(bool b) {
  return b ? "true" : "false";
}

std::string numberText(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// Port letter k of a component: a, b, then c, d... for a malformed file
// whose component has more than two lines (the verifier reports it).
std::string portName(int k) {
  return std::string(1, static_cast<char>('a' + std::min(k, 25)));
}

class GraphmlWriter {
 public:
  GraphmlWriter(const Project& project, const Architecture& arch, const std::vector<ExportedMode>& modes)
      : p_(project), a_(arch), modes_(modes) {
    for (const ExportedMode& m : modes_)
      if (m.modeIndex < 0 || m.modeIndex >= static_cast<int>(a_.modes.size()))
        throw std::invalid_argument("mode index " + std::to_string(m.modeIndex) + " is not a mode of architecture " +
                                    a_.id);
  }

  std::string write() {
    for (std::size_t l = 0; l < a_.lines.size(); ++l) {
      const ArchLine& line = a_.lines[l];
      if (line.a < 0 || line.a >= static_cast<int>(a_.nodes.size()) || line.b < 0 ||
          line.b >= static_cast<int>(a_.nodes.size()))
        throw std::invalid_argument("line " + std::to_string(l) + " joins a node that does not exist");
    }
    std::ostringstream x;
    x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">\n";
    writeKeys(x);
    x << "  <graph id=\"" << xmlEscaped(a_.id.empty() ? "architecture" : a_.id) << "\" edgedefault=\"undirected\">\n";
    std::string modeList;
    for (const ModeRouting& m : a_.modes) {
      if (!modeList.empty()) modeList += ' ';
      modeList += std::to_string(m.mode);
    }
    x << "    " << data("g_architecture", a_.id) << data("g_modes", modeList)
      << data("g_complexity_factor", std::to_string(a_.complexity.factor))
      << data("g_valves", std::to_string(std::count_if(a_.lines.begin(), a_.lines.end(),
                                                       [](const ArchLine& l) { return l.valve; })))
      << "\n";
    const auto ends = lineEnds();
    for (std::size_t n = 0; n < a_.nodes.size(); ++n) writeNode(x, static_cast<int>(n));
    for (std::size_t l = 0; l < a_.lines.size(); ++l) writeLine(x, static_cast<int>(l), ends[l]);
    x << "  </graph>\n</graphml>\n";
    return x.str();
  }

 private:
  void key(std::ostream& x, const std::string& id, const char* domain, const std::string& name, const char* type) {
    x << "  <key id=\"" << id << "\" for=\"" << domain << "\" attr.name=\"" << name << "\" attr.type=\"" << type
      << "\"/>\n";
  }

  void writeKeys(std::ostream& x) {
    key(x, "g_architecture", "graph", "architecture", "string");
    key(x, "g_modes", "graph", "modes", "string");
    key(x, "g_complexity_factor", "graph", "complexity_factor", "int");
    key(x, "g_valves", "graph", "valves", "int");
    key(x, "n_kind", "node", "kind", "string");
    key(x, "n_component", "node", "component", "string");
    key(x, "n_name", "node", "name", "string");
    key(x, "n_component_kind", "node", "component_kind", "string");
    key(x, "n_pump", "node", "pump", "boolean");
    key(x, "n_pump_side", "node", "pump_side", "string");
    key(x, "n_port", "node", "port", "string");
    key(x, "n_degree", "node", "degree", "int");
    key(x, "e_kind", "edge", "kind", "string");
    key(x, "e_line", "edge", "line", "int");
    key(x, "e_valve", "edge", "valve", "boolean");
    key(x, "e_valve_id", "edge", "valve_id", "string");
    key(x, "e_length_m", "edge", "length_m", "double");
    key(x, "e_closed_in", "edge", "closed_in", "string");
    for (const ExportedMode& m : modes_) {
      const std::string n = std::to_string(a_.modes[m.modeIndex].mode);
      key(x, "n_mode_" + n + "_group", "node", "mode_" + n + "_group", "string");
      key(x, "e_mode_" + n + "_open", "edge", "mode_" + n + "_open", "boolean");
      key(x, "e_mode_" + n + "_group", "edge", "mode_" + n + "_group", "string");
      if (!m.lineFlow_Lpm.empty()) key(x, "e_mode_" + n + "_flow_Lpm", "edge", "mode_" + n + "_flow_Lpm", "double");
    }
  }

  const Component* component(int node) const {
    const ArchNode& an = a_.nodes[node];
    if (an.kind != ArchNode::Kind::Component || an.component < 0 ||
        an.component >= static_cast<int>(p_.components.size()))
      return nullptr;
    return &p_.components[an.component];
  }

  // The GraphML node each line end attaches to: a port node for a component
  // (ports in line order), the node itself for a junction.
  std::vector<std::pair<std::string, std::string>> lineEnds() {
    std::vector<int> portsUsed(a_.nodes.size(), 0);
    degree_.assign(a_.nodes.size(), 0);
    std::vector<std::pair<std::string, std::string>> ends;
    auto endOf = [&](int node) {
      ++degree_[node];
      const std::string id = nodeId(p_, a_, node);
      if (a_.nodes[node].kind != ArchNode::Kind::Component) return id;
      return id + "." + portName(portsUsed[node]++);
    };
    for (const ArchLine& line : a_.lines) {
      std::string a = endOf(line.a);
      ends.emplace_back(std::move(a), endOf(line.b));
    }
    portCount_ = portsUsed;
    return ends;
  }

  void writeNode(std::ostream& x, int n) {
    const std::string id = xmlEscaped(nodeId(p_, a_, n));
    const Component* c = component(n);
    const bool isComponent = a_.nodes[n].kind == ArchNode::Kind::Component;
    x << "    <node id=\"" << id << "\">" << data("n_kind", isComponent ? "component" : "junction")
      << data("n_degree", std::to_string(degree_[n]));
    if (c) {
      x << data("n_component", c->id) << data("n_name", c->name)
        << data("n_component_kind", std::string(kindName(c->kind))) << data("n_pump", boolText(c->pump.has_value()))
        << data("n_pump_side", c->pump ? (c->pump->side == PumpSide::Inlet ? "inlet" : "outlet") : "");
      for (const ExportedMode& m : modes_) {
        std::string group;
        for (const GroupRouting& g : a_.modes[m.modeIndex].groups)
          if (std::find(g.components.begin(), g.components.end(), a_.nodes[n].component) != g.components.end())
            group = groupComponentSet(p_, g);
        x << data("n_mode_" + std::to_string(a_.modes[m.modeIndex].mode) + "_group", group);
      }
    }
    x << "</node>\n";
    if (!isComponent) return;
    for (int k = 0; k < portCount_[n]; ++k) {
      const std::string port = id + "." + portName(k);
      x << "    <node id=\"" << port << "\">" << data("n_kind", "port") << data("n_port", portName(k))
        << data("n_degree", "2");
      if (c) x << data("n_component", c->id);
      x << "</node>\n";
      x << "    <edge id=\"" << port << "-" << id << "\" source=\"" << port << "\" target=\"" << id << "\">"
        << data("e_kind", "port") << data("e_line", "-1") << data("e_valve", "false") << data("e_length_m", "0");
      for (const ExportedMode& m : modes_)
        x << data("e_mode_" + std::to_string(a_.modes[m.modeIndex].mode) + "_open", "true");
      x << "</edge>\n";
    }
  }

  void writeLine(std::ostream& x, int l, const std::pair<std::string, std::string>& ends) {
    const ArchLine& line = a_.lines[l];
    if (line.valve) ++valveNumber_;
    std::string closedIn;
    for (const ModeRouting& m : a_.modes)
      if (std::find(m.closedValves.begin(), m.closedValves.end(), l) != m.closedValves.end()) {
        if (!closedIn.empty()) closedIn += ' ';
        closedIn += std::to_string(m.mode);
      }
    x << "    <edge id=\"L" << l << "\" source=\"" << xmlEscaped(ends.first) << "\" target=\""
      << xmlEscaped(ends.second) << "\">" << data("e_kind", "line") << data("e_line", std::to_string(l))
      << data("e_valve", boolText(line.valve)) << data("e_valve_id", line.valve ? numberedLabel("V", valveNumber_) : "")
      << data("e_length_m", numberText(line.length_m)) << data("e_closed_in", closedIn);
    for (const ExportedMode& m : modes_) {
      const ModeRouting& routing = a_.modes[m.modeIndex];
      const std::string n = std::to_string(routing.mode);
      const bool closed =
          std::find(routing.closedValves.begin(), routing.closedValves.end(), l) != routing.closedValves.end();
      std::string group;
      for (const GroupRouting& g : routing.groups)
        if (group.empty() && std::find(g.lines.begin(), g.lines.end(), l) != g.lines.end())
          group = groupComponentSet(p_, g);
      x << data("e_mode_" + n + "_open", boolText(!closed)) << data("e_mode_" + n + "_group", group);
      if (!m.lineFlow_Lpm.empty())
        x << data("e_mode_" + n + "_flow_Lpm",
                  numberText(l < static_cast<int>(m.lineFlow_Lpm.size()) ? m.lineFlow_Lpm[l] : 0.0));
    }
    x << "</edge>\n";
  }

  const Project& p_;
  const Architecture& a_;
  const std::vector<ExportedMode>& modes_;
  std::vector<int> degree_, portCount_;
  int valveNumber_ = 0;
};

}  // namespace

std::string architectureToGraphml(const Project& project, const Architecture& arch,
                                  const std::vector<ExportedMode>& modes) {
  return GraphmlWriter(project, arch, modes).write();
}

std::string architectureToGraphml(const Project& project, const Architecture& arch) {
  std::vector<ExportedMode> modes;
  for (std::size_t m = 0; m < arch.modes.size(); ++m) modes.push_back(ExportedMode{static_cast<int>(m), {}});
  return architectureToGraphml(project, arch, modes);
}

}  // namespace tmsarch
