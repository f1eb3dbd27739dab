#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace tmsarch {

// A report figure with a fixed number of decimals; "-" for a value that is
// not a number (a metric of a run that failed).
inline std::string fixedDecimals(double v, int decimals = 2) {
  if (!std::isfinite(v)) return "-";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

}  // namespace tmsarch
