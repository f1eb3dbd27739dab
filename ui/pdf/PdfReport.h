#pragma once

#include <string>
#include <vector>

#include "core/model/Progress.h"
#include "core/report/ReportDocument.h"

namespace tmsarch {

struct PdfReportInfo {
  int pages = 0;
  std::vector<int> sectionFirstPage;  // 1-based page on which each section starts
};

// Renders the report as an A4 PDF: every section starts a new page, tables
// repeat their header after a page break, figures are drawn from their SVG.
// Written to a temporary file and renamed over `path`. Needs a
// QGuiApplication (GuiApplication.h). Throws InputError naming the file
// when it cannot be written. `progress` (stage "report") hears of every
// block drawn: done of total blocks, the section's title as detail; the last
// report, total of total, comes once the file is in place.
PdfReportInfo renderPdfReport(const ReportDocument& doc, const std::string& path,
                              const ProgressCallback& progress = {});

}  // namespace tmsarch
