#pragma once

#include <string>

#include "core/report/ReportDocument.h"

namespace tmsarch {

// A self-contained HTML page: inline CSS, figures as inline SVG, a table of
// contents linking the sections.
std::string renderHtmlReport(const ReportDocument& doc);

}  // namespace tmsarch
