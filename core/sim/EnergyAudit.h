#pragma once

#include "core/sim/TimeSeries.h"

namespace tmsarch {

// An energy balance computed from a recorded time series alone
// (docs/method.md#energy-audit): the stored-energy change of every lump
// (capacity x temperature change, from the LumpTemperature columns) against
// the integral of every boundary flow (BoundaryHeat columns, each the mean
// over the interval ending at its row). It knows nothing of the model, so a
// heat flow the model declares but does not apply, or applies but does not
// declare, shows up as a residual.
struct EnergyAudit {
  double storedChange_J = 0;
  double boundary_J = 0;  // net heat into the system
  double moved_J = 0;     // sum of the magnitudes of the boundary flows
  // |stored - boundary| / max(|stored|, moved); 0 when nothing moved.
  double residual() const;
  bool complete = false;  // the series had time, lump and boundary columns
};

EnergyAudit auditEnergy(const TimeSeries& series);

}  // namespace tmsarch
