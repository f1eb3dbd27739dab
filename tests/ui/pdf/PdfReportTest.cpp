#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <QSvgRenderer>

#include <cmath>
#include <cstdio>

#include "core/report/StudyReport.h"
#include "tests/core/study/SyntheticStudy.h"
#include "ui/pdf/GuiApplication.h"
#include "ui/pdf/PdfFigure.h"
#include "ui/pdf/PdfReport.h"

namespace tmsarch {
namespace {

std::string readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Page objects in the file ("/Type /Page" but not "/Type /Pages").
int pdfPageObjects(const std::string& pdf) {
  int n = 0;
  const std::string key = "/Type /Page";
  for (auto pos = pdf.find(key); pos != std::string::npos; pos = pdf.find(key, pos + 1))
    if (pos + key.size() < pdf.size() && pdf[pos + key.size()] != 's') ++n;
  return n;
}

std::string drawing(const Project&, const Architecture& a) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"400\" height=\"300\" viewBox=\"0 0 400 300\">"
         "<rect x=\"10\" y=\"10\" width=\"380\" height=\"280\" fill=\"#eeeeff\"/><text x=\"40\" y=\"150\">" +
         a.id + "</text></svg>";
}

TEST(PdfReport, WritesOnePagePerSectionAtLeastAndEveryPageIsInTheFile) {
  ensureGuiApplication();
  const Project& p = defaultProject();
  StudyReportOptions options;
  options.drawArchitecture = drawing;
  ReportDocument doc = buildStudyReport(p, testing::syntheticStudy(p), options);
  auto path = std::filesystem::temp_directory_path() / "tmsarch-report-test.pdf";
  std::filesystem::remove(path);
  PdfReportInfo info = renderPdfReport(doc, path.string());
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  const std::string pdf = readAll(path);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_EQ(pdfPageObjects(pdf), info.pages);
  // Every section starts on its own page, in order; the synthetic study's
  // setup takes 2 pages (the components table continues), complexity 1, the
  // six fixed-test charts 3 (two or three per page), the dynamic test 2
  // (charts, then the sequence and range tables with the energy flows), the
  // six waste-against-energy charts 3, Pareto 1, explaining the front 1 and each Pareto architecture
  // 2 (drawing and valve schedule, then the groups, the dynamic test's mode
  // and flow tables and its energy flows).
  ASSERT_EQ(info.sectionFirstPage.size(), doc.sections.size());
  for (std::size_t s = 1; s < info.sectionFirstPage.size(); ++s)
    EXPECT_GT(info.sectionFirstPage[s], info.sectionFirstPage[s - 1]);
  EXPECT_EQ(info.sectionFirstPage, std::vector<int>({1, 3, 4, 7, 9, 12, 13, 14, 16}));
  EXPECT_EQ(info.pages, 17);
  std::filesystem::remove(path);
}

// The PDF draws each figure with Qt's SVG renderer: every figure of the
// report, the energy-flow and waste figures included, must parse there.
TEST(PdfReport, EveryFigureParsesInTheSvgRenderer) {
  ensureGuiApplication();
  const Project& p = defaultProject();
  StudyReportOptions options;
  options.drawArchitecture = drawing;
  ReportDocument doc = buildStudyReport(p, testing::syntheticStudy(p), options);
  int energyFlows = 0;
  for (const ReportFigure* fig : doc.figures()) {
    QSvgRenderer renderer(QByteArray::fromStdString(fig->svg));
    EXPECT_TRUE(renderer.isValid()) << fig->id;
    EXPECT_EQ(renderer.viewBoxF().isEmpty(), false) << fig->id;
    energyFlows += fig->id.rfind("fig-energy-flows", 0) == 0;
  }
  EXPECT_EQ(energyFlows, 3);
}

// The synthetic study grown to n architectures: copies of its first, with
// metrics spread as a real study's are, four of them on the front.
StudyResult manyArchitectures(const Project& p, int n) {
  const StudyResult base = testing::syntheticStudy(p);
  StudyResult study = base;
  study.architectures.clear();
  for (int i = 0; i < n; ++i) {
    ArchitectureResult r = base.architectures[0];
    char id[16];
    std::snprintf(id, sizeof id, n > 999 ? "arch-%05d" : "arch-%03d", i + 1);
    r.arch.id = id;
    const double spread = std::sin(1.7 * i) * std::cos(0.31 * i);
    for (ScenarioResult& sr : r.scenarios) {
      sr.deltaT_cabin_K += 3 * spread;
      sr.batteryRise_K += spread;
      sr.energy_kWh += 0.2 * spread;
      for (ModeMetrics& m : sr.modes) m.waste_Lpm += 2 * spread;
    }
    r.objective = 1.5 + spread;
    r.pareto = r.paperPareto = i < 4;
    study.architectures.push_back(r);
  }
  return study;
}

PdfReportInfo renderStudy(int architectures, const std::filesystem::path& path) {
  const Project& p = defaultProject();
  StudyReportOptions options;
  options.drawArchitecture = drawing;
  const ReportDocument doc = buildStudyReport(p, manyArchitectures(p, architectures), options);
  std::filesystem::remove(path);
  return renderPdfReport(doc, path.string());
}

// Qt's SVG renderer writes each label of a chart as glyph outlines (about 3 KB
// a label): the default study's report was 5.7 MB, 210 KB a page. With the
// labels as text it is 0.52 MB, 19 KB a page; 40 KB a page leaves room for
// the real drawings, which this study replaces by a rectangle.
constexpr double kBytesPerPage = 40000;

TEST(PdfReport, ReportOf148ArchitecturesStaysUnder40KBAPage) {
  ensureGuiApplication();
  const auto path = std::filesystem::temp_directory_path() / "tmsarch-report-148.pdf";
  const PdfReportInfo info = renderStudy(148, path);
  const auto bytes = static_cast<double>(std::filesystem::file_size(path));
  RecordProperty("bytes", std::to_string(bytes));
  RecordProperty("pages", info.pages);
  EXPECT_LT(bytes / info.pages, kBytesPerPage) << bytes << " bytes, " << info.pages << " pages";
  // The labels are PDF text: the architecture labels of the charts can be
  // found in the file's text (the fonts are embedded, with a ToUnicode map).
  const std::string pdf = readAll(path);
  EXPECT_NE(pdf.find("/ToUnicode"), std::string::npos);
  std::filesystem::remove(path);
}

// With thousands of architectures the charts of one marker per architecture
// and scenario draw their marks as an image (text stays text), a chart's size
// no longer grows with the architectures: 3000 architectures, with markers
// as varied as this study makes them, take 1.0 MB a page of two charts as
// 300-DPI images, 0.5 MB at 200 DPI, and took 1.8 MB as vector marks (each
// chart's SVG is 2 MB).
constexpr double kBytesPerChartPage = 600000;

TEST(PdfReport, ChartsOf3000ArchitecturesDrawTheirMarksAsAnImage) {
  ensureGuiApplication();
  const Project& p = defaultProject();
  StudyReportOptions options;
  options.drawArchitecture = drawing;
  ReportDocument doc = buildStudyReport(p, manyArchitectures(p, 3000), options);
  // The fixed-mode section alone: its six charts hold 3000 markers per mode.
  std::erase_if(doc.sections, [](const ReportSection& s) {
    return std::none_of(s.blocks.begin(), s.blocks.end(), [](const ReportBlock& b) {
      return b.kind == ReportBlock::Kind::Figure && b.figure.id.rfind("fig-cabin-", 0) == 0;
    });
  });
  ASSERT_EQ(doc.sections.size(), 1u);
  const auto path = std::filesystem::temp_directory_path() / "tmsarch-report-3000.pdf";
  std::filesystem::remove(path);
  const PdfReportInfo info = renderPdfReport(doc, path.string());
  const auto bytes = static_cast<double>(std::filesystem::file_size(path));
  RecordProperty("bytes", std::to_string(bytes));
  RecordProperty("pages", info.pages);
  EXPECT_EQ(info.pages, 3);
  EXPECT_LT(bytes / info.pages, kBytesPerChartPage) << bytes << " bytes, " << info.pages << " pages";
  const std::string pdf = readAll(path);
  EXPECT_NE(pdf.find("/Subtype /Image"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(PdfFigure, SplitsTheTextOutOfAnSvgWithItsPlaceAndStyle) {
  const QByteArray svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 50\">"
      "<g transform=\"translate(4 40)\" fill=\"#336699\"><circle cx=\"1\" cy=\"2\" r=\"3\"/>"
      "<text x=\"10\" y=\"-5\" font-size=\"11.00\" text-anchor=\"middle\">J&#45;1  pump</text></g>"
      "<text x=\"16\" y=\"20\" font-size=\"12\" font-weight=\"bold\" fill=\"#222222\" "
      "transform=\"rotate(-90 16 20)\">energy</text><line x1=\"0\" y1=\"0\" x2=\"1\" y2=\"1\"/></svg>";
  const SvgFigureParts parts = splitSvgText(svg);
  EXPECT_EQ(parts.shapeElements, 2);
  EXPECT_FALSE(parts.shapes.contains("<text"));
  EXPECT_TRUE(parts.shapes.contains("<circle"));
  ASSERT_EQ(parts.texts.size(), 2u);
  const SvgTextItem& label = parts.texts[0];
  EXPECT_EQ(label.text, QString("J-1 pump"));
  EXPECT_EQ(label.anchor, QString("middle"));
  EXPECT_DOUBLE_EQ(label.size, 11.0);
  EXPECT_EQ(label.fill, QColor(0x33, 0x66, 0x99));  // from its group
  EXPECT_EQ(label.transform.map(label.at), QPointF(14, 35));
  const SvgTextItem& axis = parts.texts[1];
  EXPECT_TRUE(axis.bold);
  EXPECT_EQ(axis.anchor, QString("start"));
  // rotate(-90) about (16, 20): a point 10 units right of it goes 10 up.
  const QPointF turned = axis.transform.map(QPointF(26, 20));
  EXPECT_NEAR(turned.x(), 16, 1e-9);
  EXPECT_NEAR(turned.y(), 10, 1e-9);
}

// Every block drawn is one step, the file moved into place the last: the
// count rises one at a time to its total.
TEST(PdfReport, ProgressCountsEveryBlockUpToTheFinishedFile) {
  ensureGuiApplication();
  const Project& p = defaultProject();
  StudyReportOptions options;
  options.drawArchitecture = drawing;
  const ReportDocument doc = buildStudyReport(p, testing::syntheticStudy(p), options);
  std::int64_t blocks = 0;
  for (const ReportSection& s : doc.sections) blocks += static_cast<std::int64_t>(s.blocks.size());
  const auto path = std::filesystem::temp_directory_path() / "tmsarch-report-progress.pdf";
  std::vector<ProgressReport> reports;
  bool fileThereAtTheEnd = false;
  renderPdfReport(doc, path.string(), [&](const ProgressReport& r) {
    reports.push_back(r);
    if (r.done == r.total) fileThereAtTheEnd = std::filesystem::exists(path);
  });
  ASSERT_EQ(static_cast<std::int64_t>(reports.size()), blocks + 1);
  for (std::size_t i = 0; i < reports.size(); ++i) {
    EXPECT_EQ(reports[i].stage, "report");
    EXPECT_EQ(reports[i].done, static_cast<std::int64_t>(i) + 1);
    EXPECT_EQ(reports[i].total, blocks + 1);
  }
  EXPECT_EQ(reports.front().detail, doc.sections.front().title);
  EXPECT_TRUE(fileThereAtTheEnd);
  std::filesystem::remove(path);
}

TEST(PdfReport, UnwritablePathIsAnInputErrorNamingIt) {
  ensureGuiApplication();
  ReportDocument doc;
  doc.title = "t";
  try {
    renderPdfReport(doc, "/nonexistent-dir/report.pdf");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).file, "/nonexistent-dir/report.pdf");
  }
}

}  // namespace
}  // namespace tmsarch
