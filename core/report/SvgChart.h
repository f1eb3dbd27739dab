#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tmsarch {

// A small SVG chart writer for the report: axes with "nice" ticks and
// labels, units in the axis titles, a legend. Output uses presentation
// attributes only (no CSS), so browsers and Qt's SVG Tiny renderer draw the
// same picture.

// Values per category (architectures along x), drawn as grouped bars,
// stacked bars or markers. An unset value is left out.
struct CategorySeries {
  std::string name;
  std::vector<std::optional<double>> values;  // one per category
  std::string color;                          // empty: palette colour
};

struct CategoryChart {
  enum class Style { GroupedBars, StackedBars, Markers };
  std::string title;
  std::string xLabel;
  std::string yLabel;  // with unit: "energy [kWh]"
  std::vector<std::string> categories;
  std::vector<CategorySeries> series;
  Style style = Style::GroupedBars;
  int width = 900;
  int height = 400;
};

// Points in x-y; optional line through the points in the order given.
struct XYPoint {
  double x = 0;
  double y = 0;
  std::string label;  // drawn beside the marker when set
};

struct XYSeries {
  std::string name;
  std::vector<XYPoint> points;
  std::string color;
  bool markers = true;
  bool line = false;
  bool stepLine = false;  // horizontal-then-vertical steps (a Pareto staircase)
  double markerRadius = 4;
};

struct XYChart {
  std::string title;
  std::string xLabel;
  std::string yLabel;
  std::vector<XYSeries> series;
  bool xFromZero = false;
  bool yFromZero = false;
  int width = 900;
  int height = 400;
};

std::string renderCategoryChart(const CategoryChart& chart);
std::string renderXYChart(const XYChart& chart);

// Tick positions covering [lo, hi] with a step of 1, 2 or 5 x 10^k and about
// `target` intervals; the first tick <= lo and the last >= hi.
std::vector<double> niceTicks(double lo, double hi, int target = 5);
// Tick label with as many decimals as the step needs ("0.25", "100").
std::string tickLabel(double value, double step);
// Palette colour i (cycled), a hex string.
std::string paletteColor(std::size_t i);
std::string escapeXml(const std::string& text);

}  // namespace tmsarch
