#include "core/sim/EnergyAudit.h"

#include <algorithm>
#include <cmath>

namespace tmsarch {

double EnergyAudit::residual() const {
  const double scale = std::max(std::abs(storedChange_J), moved_J);
  return scale > 0 ? std::abs(storedChange_J - boundary_J) / scale : 0.0;
}

EnergyAudit auditEnergy(const TimeSeries& s) {
  EnergyAudit a;
  const int time = s.find(Signal::Time);
  if (time < 0 || s.rows.size() < 2) return a;
  bool lumps = false, boundary = false;
  const auto& first = s.rows.front();
  const auto& last = s.rows.back();
  for (std::size_t c = 0; c < s.columns.size(); ++c) {
    const SeriesColumn& col = s.columns[c];
    if (col.signal == Signal::LumpTemperature && col.capacity_J_per_K > 0) {
      a.storedChange_J += col.capacity_J_per_K * (last[c] - first[c]);
      lumps = true;
    } else if (col.signal == Signal::BoundaryHeat) {
      boundary = true;
      for (std::size_t i = 1; i < s.rows.size(); ++i) {
        const double dt = s.rows[i][time] - s.rows[i - 1][time];
        a.boundary_J += s.rows[i][c] * dt;
        a.moved_J += std::abs(s.rows[i][c]) * dt;
      }
    }
  }
  a.complete = lumps && boundary;
  return a;
}

}  // namespace tmsarch
