#include "core/plant/ArchitectureLayout.h"

#include <graphviz/gvc.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "core/model/ArchitectureFile.h"
#include "core/plant/GraphvizLayout.h"
#include "core/plant/GraphvizLock.h"
#include "core/plant/NumberedLabel.h"

namespace tmsarch {
namespace {

constexpr double kPointsPerInch = 72.0;

std::string attribute(void* object, const char* name) {
  const char* value = agget(object, const_cast<char*>(name));
  return value ? std::string(value) : std::string();
}

bool parsePoint(const std::string& text, LayoutPoint* p) {
  return std::sscanf(text.c_str(), "%lf,%lf", &p->x, &p->y) == 2;
}

}  // namespace

std::vector<LayoutPoint> graphvizSplinePoints(const std::string& pos) {
  std::vector<LayoutPoint> points;
  std::istringstream in(pos);
  std::string token;
  while (in >> token) {
    if (token.rfind("e,", 0) == 0 || token.rfind("s,", 0) == 0) continue;
    if (token == ";") break;  // further splines of the same edge (concentrated) are not used
    LayoutPoint p;
    if (parsePoint(token, &p)) points.push_back(p);
  }
  return points;
}

LayoutPoint splineMidpoint(const std::vector<LayoutPoint>& spline, double* angleDeg) {
  *angleDeg = 0;
  if (spline.empty()) return {};
  const std::size_t segments = (spline.size() - 1) / 3;
  if (segments == 0) return spline[0];
  // The middle segment at t = 1/2, or the joint between the two middle ones.
  const std::size_t k = segments / 2;
  LayoutPoint at, tangent;
  if (segments % 2 == 1) {
    const LayoutPoint &p0 = spline[3 * k], &p1 = spline[3 * k + 1], &p2 = spline[3 * k + 2], &p3 = spline[3 * k + 3];
    at = {(p0.x + 3 * p1.x + 3 * p2.x + p3.x) / 8, (p0.y + 3 * p1.y + 3 * p2.y + p3.y) / 8};
    tangent = {p3.x + p2.x - p1.x - p0.x, p3.y + p2.y - p1.y - p0.y};
  } else {
    at = spline[3 * k];
    tangent = {spline[3 * k + 1].x - spline[3 * k - 1].x, spline[3 * k + 1].y - spline[3 * k - 1].y};
  }
  *angleDeg = std::atan2(tangent.y, tangent.x) * 180.0 / 3.14159265358979323846;
  return at;
}

namespace {

// DOT's "\\n" line break as a real newline, ready to draw.
std::string unescapeLabel(const std::string& dotLabel) {
  std::string out;
  for (std::size_t i = 0; i < dotLabel.size(); ++i) {
    if (dotLabel[i] == '\\' && i + 1 < dotLabel.size() && dotLabel[i + 1] == 'n') {
      out += '\n';
      ++i;
    } else {
      out += dotLabel[i];
    }
  }
  return out;
}

}  // namespace

ArchitectureLayout layoutArchitecture(const Project& project, const Architecture& arch, const ArchitectureView& view,
                                      const std::string& engine) {
  const std::string dot = architectureToDot(project, arch, view);
  const ArchitectureViewState state = viewState(arch, view);
  ArchitectureLayout out;

  const std::string used = layoutEngineFor(arch, view, engine);
  std::lock_guard<std::mutex> lock(graphvizMutex());
  GraphvizLayout layout(dot, used);
  Agraph_t* g = layout.graph();
  attach_attrs(g);

  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::sscanf(attribute(g, "bb").c_str(), "%lf,%lf,%lf,%lf", &x0, &y0, &x1, &y1);
  out.width = x1 - x0;
  out.height = y1 - y0;
  auto toScene = [&](LayoutPoint p) { return LayoutPoint{p.x - x0, y1 - p.y}; };
  // Graphviz moves its drawing to the origin; a placed node tells by how
  // much, so that the layout is in the frame of the saved positions.
  LayoutPoint shift;
  if (used != "dot")
    for (std::size_t n = 0; n < arch.nodes.size(); ++n) {
      const NodePosition* saved = savedPosition(arch, static_cast<int>(n));
      Agnode_t* gn =
          saved ? agnode(g, const_cast<char*>(nodeId(project, arch, static_cast<int>(n)).c_str()), 0) : nullptr;
      LayoutPoint p;
      if (!gn || !parsePoint(attribute(gn, "pos"), &p)) continue;
      shift = {saved->x - p.x, saved->y - p.y};
      break;
    }
  out.origin = {x0 + shift.x, y1 + shift.y};

  for (std::size_t n = 0; n < arch.nodes.size(); ++n) {
    NodeLayout node;
    node.archNode = static_cast<int>(n);
    node.id = nodeId(project, arch, static_cast<int>(n));
    node.component = arch.nodes[n].kind == ArchNode::Kind::Component;
    node.pumped = node.component && arch.nodes[n].component >= 0 &&
                  arch.nodes[n].component < static_cast<int>(project.components.size()) &&
                  project.components[arch.nodes[n].component].pump.has_value();
    node.group = state.nodeGroup[n];
    if (node.group >= 0) node.colour = state.groupColours[node.group];
    if (Agnode_t* gn = agnode(g, const_cast<char*>(node.id.c_str()), 0)) {
      LayoutPoint p;
      if (parsePoint(attribute(gn, "pos"), &p)) node.centre = toScene(p);
      node.width = std::atof(attribute(gn, "width").c_str()) * kPointsPerInch;
      node.height = std::atof(attribute(gn, "height").c_str()) * kPointsPerInch;
      node.label = unescapeLabel(attribute(gn, "label"));
    } else {
      node.shown = false;  // left out of a mode-only view
    }
    out.nodes.push_back(std::move(node));
  }

  out.edges.resize(arch.lines.size());
  for (std::size_t l = 0; l < arch.lines.size(); ++l) {
    EdgeLayout& e = out.edges[l];
    e.archLine = static_cast<int>(l);
    e.tail = arch.lines[l].a;
    e.head = arch.lines[l].b;
    e.valve = arch.lines[l].valve;
    e.closed = state.lineClosed[l];
    e.group = state.lineGroup[l];
    if (e.group >= 0) e.colour = state.groupColours[e.group];
    e.flowDirection = state.flowDirection[l];
    if (e.valve) e.label = numberedLabel("V", state.valveNumber[l]);
    e.shown = false;  // until Graphviz has it
  }
  for (Agnode_t* n = agfstnode(g); n; n = agnxtnode(g, n))
    for (Agedge_t* edge = agfstout(g, n); edge; edge = agnxtout(g, edge)) {
      const std::string id = attribute(edge, "id");
      if (id.size() < 2 || id[0] != 'L') continue;
      const int l = std::atoi(id.c_str() + 1);
      if (l < 0 || l >= static_cast<int>(arch.lines.size())) continue;
      EdgeLayout& e = out.edges[l];
      e.shown = true;
      for (const LayoutPoint& p : graphvizSplinePoints(attribute(edge, "pos"))) e.spline.push_back(toScene(p));
      LayoutPoint lp;
      if (parsePoint(attribute(edge, "lp"), &lp)) {
        e.hasLabel = true;
        e.labelPosition = toScene(lp);
      }
    }
  return out;
}

}  // namespace tmsarch
