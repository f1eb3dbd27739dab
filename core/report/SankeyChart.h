#pragma once

#include <string>
#include <vector>

namespace tmsarch {

// A Sankey-style flow figure as SVG: inputs stacked on the left, outputs on
// the right, every band joined to one central node. A band's width is
// proportional to its value, the same scale on both sides, so the picture
// shows where the energy of a run went (docs/method.md#metrics).
struct SankeyFlow {
  std::string label;
  double value = 0;  // >= 0; zero or negative flows are left out
  std::string color;
};

struct SankeyChart {
  std::string title;
  std::string centreLabel;
  std::string unit = "kWh";
  std::vector<SankeyFlow> inputs;
  std::vector<SankeyFlow> outputs;
  int width = 900;
  int height = 420;
};

// Bands are drawn as stroked centre lines (`<path ... stroke-width="w">`),
// inputs first, then outputs, each in the order given.
std::string renderSankeyChart(const SankeyChart& chart);

// Pixels per unit of value the chart uses (the band of value v is v x scale
// wide); 0 when there is nothing to draw.
double sankeyScale(const SankeyChart& chart);

}  // namespace tmsarch
