#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/enumerate/Coverage.h"
#include "core/report/ReportDocument.h"

namespace tmsarch {

// The report's words for the coverage figures (CoverageFigures.h): one
// sentence (found, estimated reachable, interval, share) and a table of the
// architectures per complexity factor.
std::string coverageSentence(const std::optional<CoverageEstimate>& estimate);
ReportTable complexityDistributionTable(const std::map<int, std::int64_t>& distribution);

}  // namespace tmsarch
