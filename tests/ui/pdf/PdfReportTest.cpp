#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <QSvgRenderer>

#include "core/report/StudyReport.h"
#include "tests/core/study/SyntheticStudy.h"
#include "ui/pdf/GuiApplication.h"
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
