#pragma once

#include <QString>
#include <vector>

namespace tmsarch::ui {

class StudyResults;

// The brushed architectures as CSV (docs/method.md#exploring-the-metrics):
// a header "id,verified,pareto," then every StudyMetrics key with its unit
// ("weighted_energy_kWh"), one line per row in `rows`; an unknown value is
// an empty field. Numbers are written with 10 significant digits.
QString selectionCsv(const StudyResults& results, const std::vector<int>& rows);

// Writes selectionCsv atomically; false with the reason in `error`.
bool writeSelectionCsv(const StudyResults& results, const std::vector<int>& rows, const QString& path, QString* error);

}  // namespace tmsarch::ui
