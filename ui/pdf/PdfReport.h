#pragma once

#include <string>
#include <vector>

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
// when it cannot be written.
PdfReportInfo renderPdfReport(const ReportDocument& doc, const std::string& path);

}  // namespace tmsarch
