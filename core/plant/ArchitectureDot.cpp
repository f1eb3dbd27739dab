#include "plant/ArchitectureDot.h"

#include <graphviz/gvc.h>

#include <memory>
#include <sstream>
#include <stdexcept>

#include "model/ArchitectureFile.h"
#include "plant/GraphvizLayout.h"
#include "plant/GraphvizLock.h"

namespace tmsarch {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

// Several lines as one DOT string, joined by DOT's "\\n" line break.
std::string quotedLines(const std::vector<std::string>& lines) {
  std::string joined;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string one = quoted(lines[i]);
    if (i) joined += "\\n";
    joined += one.substr(1, one.size() - 2);
  }
  return "\"" + joined + "\"";
}

constexpr const char* kClosedColour = "#b0b0b0";
constexpr const char* kIdleFill = "#e6e6e6";
constexpr const char* kComponentFill = "#dce9f7";

}  // namespace

std::string groupColour(int group) {
  static const char* palette[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2"};
  constexpr int n = sizeof(palette) / sizeof(palette[0]);
  return palette[((group % n) + n) % n];
}

ArchitectureViewState viewState(const Architecture& arch, const ArchitectureView& view) {
  ArchitectureViewState s;
  s.nodeGroup.assign(arch.nodes.size(), -1);
  s.lineGroup.assign(arch.lines.size(), -1);
  s.lineClosed.assign(arch.lines.size(), 0);
  s.valveNumber.assign(arch.lines.size(), 0);
  int k = 0;
  for (std::size_t l = 0; l < arch.lines.size(); ++l)
    if (arch.lines[l].valve) s.valveNumber[l] = ++k;
  if (view.modeIndex < 0 || view.modeIndex >= static_cast<int>(arch.modes.size())) return s;
  const ModeRouting& routing = arch.modes[view.modeIndex];
  for (std::size_t g = 0; g < routing.groups.size(); ++g) {
    for (int l : routing.groups[g].lines)
      if (l >= 0 && l < static_cast<int>(arch.lines.size()) && s.lineGroup[l] < 0) s.lineGroup[l] = static_cast<int>(g);
    for (std::size_t n = 0; n < arch.nodes.size(); ++n)
      for (int c : routing.groups[g].components)
        if (arch.nodes[n].kind == ArchNode::Kind::Component && arch.nodes[n].component == c)
          s.nodeGroup[n] = static_cast<int>(g);
  }
  for (int l : routing.closedValves)
    if (l >= 0 && l < static_cast<int>(arch.lines.size())) s.lineClosed[l] = 1;
  return s;
}

std::string architectureToDot(const Project& project, const Architecture& arch, const ArchitectureView& view) {
  const ArchitectureViewState state = viewState(arch, view);
  const bool modeView = view.modeIndex >= 0 && view.modeIndex < static_cast<int>(arch.modes.size());
  std::ostringstream dot;
  dot << "graph " << quoted(arch.id.empty() ? "architecture" : arch.id) << " {\n";
  dot << "  graph [overlap=false, splines=true, sep=\"+12\", fontname=\"Helvetica\"";
  if (modeView) dot << ", label=" << quoted("mode " + std::to_string(arch.modes[view.modeIndex].mode));
  dot << "];\n";
  dot << "  node [fontname=\"Helvetica\", fontsize=11];\n  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (std::size_t n = 0; n < arch.nodes.size(); ++n) {
    const ArchNode& node = arch.nodes[n];
    const std::string id = nodeId(project, arch, static_cast<int>(n));
    dot << "  " << quoted(id) << " [";
    if (node.kind == ArchNode::Kind::Component) {
      const bool pumped = node.component >= 0 && node.component < static_cast<int>(project.components.size()) &&
                          project.components[node.component].pump.has_value();
      std::string fill = kComponentFill;
      if (modeView) fill = state.nodeGroup[n] >= 0 ? groupColour(state.nodeGroup[n]) + "40" : kIdleFill;
      dot << "class=\"component\", shape=box, style=\"rounded,filled\", fillcolor=" << quoted(fill)
          << ", label=" << (pumped ? quotedLines({id, "pump"}) : quoted(id));
      if (pumped) dot << ", peripheries=2";
      if (modeView && state.nodeGroup[n] >= 0) dot << ", color=" << quoted(groupColour(state.nodeGroup[n]));
    } else {
      dot << "class=\"junction\", shape=point, width=0.08, xlabel=" << quoted(id);
    }
    dot << "];\n";
  }
  for (std::size_t l = 0; l < arch.lines.size(); ++l) {
    const ArchLine& line = arch.lines[l];
    if (line.a < 0 || line.a >= static_cast<int>(arch.nodes.size()) || line.b < 0 ||
        line.b >= static_cast<int>(arch.nodes.size()))
      throw std::invalid_argument("line " + std::to_string(l) + " joins a node that does not exist");
    dot << "  " << quoted(nodeId(project, arch, line.a)) << " -- " << quoted(nodeId(project, arch, line.b))
        << " [id=\"L" << l << "\"";
    if (line.valve) dot << ", label=\"V" << state.valveNumber[l] << "\", penwidth=2";
    if (state.lineClosed[l])
      dot << ", color=\"" << kClosedColour << "\", fontcolor=\"" << kClosedColour << "\", style=dashed";
    else if (state.lineGroup[l] >= 0)
      dot << ", color=" << quoted(groupColour(state.lineGroup[l])) << ", penwidth=2.5";
    dot << "];\n";
  }
  dot << "}\n";
  return dot.str();
}

std::string architectureToSvg(const Project& project, const Architecture& arch, const ArchitectureView& view,
                              const std::string& engine) {
  const std::string dot = architectureToDot(project, arch, view);
  std::lock_guard<std::mutex> lock(graphvizMutex());
  GraphvizLayout layout(dot, engine);
  char* data = nullptr;
  unsigned int length = 0;
  const int rc = gvRenderData(layout.context(), layout.graph(), "svg", &data, &length);
  std::string svg = rc == 0 && data ? std::string(data, length) : std::string();
  if (data) gvFreeRenderData(data);
  if (rc != 0) throw std::runtime_error("Graphviz could not render SVG");
  return svg;
}

}  // namespace tmsarch
