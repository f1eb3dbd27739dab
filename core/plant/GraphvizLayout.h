#pragma once

#include <string>

#include <graphviz/gvc.h>

namespace tmsarch {

// A graph read from DOT text and laid out by a Graphviz engine, freed (layout
// and graph) when it goes out of scope. Construct and use it only while
// holding graphvizMutex(). Throws std::runtime_error when Graphviz cannot
// read or lay out the graph.
class GraphvizLayout {
 public:
  GraphvizLayout(const std::string& dot, const std::string& engine);
  ~GraphvizLayout();
  GraphvizLayout(const GraphvizLayout&) = delete;
  GraphvizLayout& operator=(const GraphvizLayout&) = delete;

  GVC_t* context() const { return gvc_; }
  Agraph_t* graph() const { return graph_; }

 private:
  GVC_t* gvc_ = nullptr;
  Agraph_t* graph_ = nullptr;
};

}  // namespace tmsarch
