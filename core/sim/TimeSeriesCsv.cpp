#include "core/sim/TimeSeriesCsv.h"

#include <ostream>

namespace tmsarch {

void writeTimeSeriesCsv(const TimeSeries& series, std::ostream& out) {
  for (std::size_t j = 0; j < series.columns.size(); ++j) out << (j ? "," : "") << series.columns[j].header;
  out << "\n";
  const auto precision = out.precision(8);
  for (const auto& row : series.rows) {
    for (std::size_t j = 0; j < row.size(); ++j) out << (j ? "," : "") << row[j];
    out << "\n";
  }
  out.precision(precision);
}

}  // namespace tmsarch
