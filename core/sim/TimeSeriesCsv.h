#pragma once

#include <iosfwd>

#include "core/sim/TimeSeries.h"

namespace tmsarch {

// One header line with the column names, then one line per sample.
void writeTimeSeriesCsv(const TimeSeries& series, std::ostream& out);

}  // namespace tmsarch
