#include "plant/ArchitectureGraphml.h"

#include <sstream>
#include <stdexcept>

#include "model/ArchitectureFile.h"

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

}  // namespace

std::string architectureToGraphml(const Project& project, const Architecture& arch) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">\n"
       "  <key id=\"kind\" for=\"node\" attr.name=\"kind\" attr.type=\"string\"/>\n"
       "  <key id=\"pump\" for=\"node\" attr.name=\"pump\" attr.type=\"boolean\"/>\n"
       "  <key id=\"valve\" for=\"edge\" attr.name=\"valve\" attr.type=\"boolean\"/>\n"
       "  <key id=\"length_m\" for=\"edge\" attr.name=\"length_m\" attr.type=\"double\"/>\n"
       "  <key id=\"closed_in\" for=\"edge\" attr.name=\"closed_in\" attr.type=\"string\"/>\n";
  x << "  <graph id=\"" << xmlEscaped(arch.id.empty() ? "architecture" : arch.id) << "\" edgedefault=\"undirected\">\n";
  for (std::size_t n = 0; n < arch.nodes.size(); ++n) {
    const ArchNode& node = arch.nodes[n];
    const bool component = node.kind == ArchNode::Kind::Component;
    const bool pumped = component && node.component >= 0 &&
                        node.component < static_cast<int>(project.components.size()) &&
                        project.components[node.component].pump.has_value();
    x << "    <node id=\"" << xmlEscaped(nodeId(project, arch, static_cast<int>(n))) << "\"><data key=\"kind\">"
      << (component ? "component" : "junction") << "</data><data key=\"pump\">" << (pumped ? "true" : "false")
      << "</data></node>\n";
  }
  for (std::size_t l = 0; l < arch.lines.size(); ++l) {
    const ArchLine& line = arch.lines[l];
    if (line.a < 0 || line.a >= static_cast<int>(arch.nodes.size()) || line.b < 0 ||
        line.b >= static_cast<int>(arch.nodes.size()))
      throw std::invalid_argument("line " + std::to_string(l) + " joins a node that does not exist");
    std::string closedIn;
    for (const ModeRouting& m : arch.modes)
      for (int c : m.closedValves)
        if (c == static_cast<int>(l)) {
          if (!closedIn.empty()) closedIn += ' ';
          closedIn += std::to_string(m.mode);
        }
    x << "    <edge id=\"L" << l << "\" source=\"" << xmlEscaped(nodeId(project, arch, line.a)) << "\" target=\""
      << xmlEscaped(nodeId(project, arch, line.b)) << "\"><data key=\"valve\">" << (line.valve ? "true" : "false")
      << "</data><data key=\"length_m\">" << line.length_m << "</data><data key=\"closed_in\">" << closedIn
      << "</data></edge>\n";
  }
  x << "  </graph>\n</graphml>\n";
  return x.str();
}

}  // namespace tmsarch
