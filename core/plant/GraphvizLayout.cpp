#include "core/plant/GraphvizLayout.h"

#include <stdexcept>

namespace tmsarch {

GraphvizLayout::GraphvizLayout(const std::string& dot, const std::string& engine) : gvc_(gvContext()) {
  graph_ = agmemread(dot.c_str());
  if (!graph_) {
    gvFreeContext(gvc_);
    throw std::runtime_error("Graphviz could not read the architecture graph");
  }
  if (gvLayout(gvc_, graph_, engine.c_str()) != 0) {
    agclose(graph_);
    gvFreeContext(gvc_);
    throw std::runtime_error("Graphviz layout \"" + engine + "\" failed");
  }
}

GraphvizLayout::~GraphvizLayout() {
  gvFreeLayout(gvc_, graph_);
  agclose(graph_);
  gvFreeContext(gvc_);
}

}  // namespace tmsarch
