#include <gtest/gtest.h>

#include "core/report/SankeyChart.h"
#include "tests/core/study/SvgWellFormed.h"

namespace tmsarch {
namespace {

TEST(SankeyChart, BandWidthsAreProportionalToTheValuesOnOneScale) {
  SankeyChart chart;
  chart.title = "flows";
  chart.centreLabel = "system";
  chart.inputs = {{"compressor", 2.0, ""}, {"unused", 0.0, ""}, {"pumps", 1.0, ""}, {"wrong sign", -1.0, ""}};
  chart.outputs = {{"to cabin", 3.0, "#1f77b4"}};
  // 420 px high, 50 top, 20 bottom, one 10 px gap between the two drawn
  // inputs: 340 px for 3 kWh.
  EXPECT_NEAR(sankeyScale(chart), 340.0 / 3.0, 1e-12);
  const std::string svg = renderSankeyChart(chart);
  EXPECT_EQ(testing::svgWellFormedness(svg), "");
  const std::vector<double> widths = testing::pathStrokeWidths(svg);
  ASSERT_EQ(widths.size(), 3u);  // zero and negative flows are not drawn
  EXPECT_NEAR(widths[0], 226.67, 0.005);
  EXPECT_NEAR(widths[1], 113.33, 0.005);
  EXPECT_NEAR(widths[2], 340.00, 0.005);
  EXPECT_NE(svg.find(">compressor 2 kWh</text>"), std::string::npos);
  EXPECT_NE(svg.find(">to cabin 3 kWh</text>"), std::string::npos);
  EXPECT_EQ(svg.find("unused"), std::string::npos);
  EXPECT_EQ(svg.find("wrong sign"), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"#1f77b4\""), std::string::npos);
}

TEST(SankeyChart, NothingToDrawSaysSo) {
  SankeyChart chart;
  chart.inputs = {{"a", 0.0, ""}};
  EXPECT_EQ(sankeyScale(chart), 0.0);
  const std::string svg = renderSankeyChart(chart);
  EXPECT_EQ(testing::svgWellFormedness(svg), "");
  EXPECT_NE(svg.find("no energy flows"), std::string::npos);
  EXPECT_EQ(svg.find("<path"), std::string::npos);
}

TEST(SvgWellFormedness, FindsUnclosedAndMismatchedTags) {
  EXPECT_EQ(testing::svgWellFormedness("<svg><g></g></svg>"), "");
  EXPECT_EQ(testing::svgWellFormedness("<svg><g></svg>"), "unexpected </svg>");
  EXPECT_EQ(testing::svgWellFormedness("<svg><rect x=\"1/></svg>"), "unbalanced quotes in <rect x=\"1/>");
  EXPECT_EQ(testing::svgWellFormedness("<svg>"), "<svg> not closed");
}

}  // namespace
}  // namespace tmsarch
