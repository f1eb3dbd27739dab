#include "core/report/SankeyChart.h"

#include <algorithm>
#include <cstdio>

#include "core/report/SvgChart.h"

namespace tmsarch {
namespace {

constexpr double kTop = 50, kBottom = 20, kGap = 10, kNodeWidth = 14;

std::string fmt(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

std::vector<SankeyFlow> drawn(const std::vector<SankeyFlow>& flows) {
  std::vector<SankeyFlow> out;
  for (const SankeyFlow& f : flows)
    if (f.value > 0) out.push_back(f);
  return out;
}

double total(const std::vector<SankeyFlow>& flows) {
  double sum = 0;
  for (const SankeyFlow& f : flows) sum += f.value;
  return sum;
}

std::string label(const SankeyFlow& f, const std::string& unit) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, " %.3g ", f.value);
  return f.label + buffer + unit;
}

std::string textAt(double x, double y, const std::string& s, const std::string& anchor, int size = 12) {
  return "<text x=\"" + fmt(x) + "\" y=\"" + fmt(y) + "\" font-family=\"sans-serif\" font-size=\"" +
         std::to_string(size) + "\" text-anchor=\"" + anchor + "\" fill=\"#222222\">" + escapeXml(s) + "</text>\n";
}

std::string rectAt(double x, double y, double w, double h, const std::string& fill) {
  return "<rect x=\"" + fmt(x) + "\" y=\"" + fmt(y) + "\" width=\"" + fmt(w) + "\" height=\"" + fmt(h) + "\" fill=\"" +
         fill + "\"/>\n";
}

// A band from (x0, y0) to (x1, y1), both centre-line points, as an S-curve.
std::string bandPath(double x0, double y0, double x1, double y1, double width, const std::string& color) {
  const double mid = (x0 + x1) / 2;
  return "<path d=\"M " + fmt(x0) + " " + fmt(y0) + " C " + fmt(mid) + " " + fmt(y0) + " " + fmt(mid) + " " + fmt(y1) +
         " " + fmt(x1) + " " + fmt(y1) + "\" fill=\"none\" stroke=\"" + color +
         "\" stroke-opacity=\"0.55\" stroke-width=\"" + fmt(width) + "\"/>\n";
}

}  // namespace

double sankeyScale(const SankeyChart& chart) {
  const auto in = drawn(chart.inputs), out = drawn(chart.outputs);
  const double larger = std::max(total(in), total(out));
  if (larger <= 0) return 0;
  const std::size_t gaps = std::max(in.size(), out.size()) - 1;
  const double room = chart.height - kTop - kBottom - kGap * static_cast<double>(gaps);
  return std::max(room, 1.0) / larger;
}

std::string renderSankeyChart(const SankeyChart& chart) {
  const double w = chart.width, h = chart.height;
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.2\" baseProfile=\"tiny\" width=\"" +
                    std::to_string(chart.width) + "\" height=\"" + std::to_string(chart.height) + "\" viewBox=\"0 0 " +
                    std::to_string(chart.width) + " " + std::to_string(chart.height) + "\">\n" +
                    rectAt(0, 0, w, h, "#ffffff");
  svg += textAt(w / 2, 22, chart.title, "middle", 14);
  const auto in = drawn(chart.inputs), out = drawn(chart.outputs);
  const double scale = sankeyScale(chart);
  if (scale <= 0) return svg + textAt(w / 2, h / 2, "no energy flows", "middle") + "</svg>\n";

  const double leftX = w * 0.24, rightX = w * 0.76 - kNodeWidth, centreX = w / 2 - kNodeWidth / 2;
  const double centreHeight = std::max(total(in), total(out)) * scale;
  const double centreTop = kTop + (h - kTop - kBottom - centreHeight) / 2;
  svg += rectAt(centreX, centreTop, kNodeWidth, centreHeight, "#555555");
  svg += textAt(w / 2, kTop - 8, chart.centreLabel, "middle", 11);  // above every band

  // Each side is centred vertically; its bands enter the central node
  // stacked without gaps, the larger side filling it.
  auto side = [&](const std::vector<SankeyFlow>& flows, bool left) -> std::string {
    if (flows.empty()) return "";
    const double height = total(flows) * scale + kGap * static_cast<double>(flows.size() - 1);
    double y = kTop + (h - kTop - kBottom - height) / 2;
    double centreY = centreTop + (centreHeight - total(flows) * scale) / 2;
    std::string part;
    for (std::size_t i = 0; i < flows.size(); ++i) {
      const SankeyFlow& f = flows[i];
      const double band = f.value * scale;
      const std::string color = f.color.empty() ? paletteColor(i + (left ? 0 : 6)) : f.color;
      const double nodeX = left ? leftX : rightX;
      part += rectAt(nodeX, y, kNodeWidth, band, color);
      if (left)
        part += bandPath(nodeX + kNodeWidth, y + band / 2, centreX, centreY + band / 2, band, color);
      else
        part += bandPath(centreX + kNodeWidth, centreY + band / 2, nodeX, y + band / 2, band, color);
      part += left ? textAt(nodeX - 6, y + band / 2 + 4, label(f, chart.unit), "end")
                   : textAt(nodeX + kNodeWidth + 6, y + band / 2 + 4, label(f, chart.unit), "start");
      y += band + kGap;
      centreY += band;
    }
    return part;
  };
  svg += side(in, true);
  svg += side(out, false);
  return svg + "</svg>\n";
}

}  // namespace tmsarch
