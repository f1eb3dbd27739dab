#pragma once

#include <algorithm>
#include <cmath>

namespace tmsarch::effectiveness {

// Heat-exchanger effectiveness relations (docs/method.md#devices), each for
// NTU = UA / C_min and capacity ratio cr = C_min / C_max.

// One stream against a reservoir at fixed temperature (cr = 0): a lumped
// mass, a condensing or evaporating refrigerant.
inline double reservoir(double ntu) {
  return 1.0 - std::exp(-ntu);
}

inline double counterflow(double ntu, double cr) {
  if (std::abs(1.0 - cr) < 1e-9) return ntu / (1.0 + ntu);
  const double x = std::exp(-ntu * (1.0 - cr));
  return (1.0 - x) / (1.0 - cr * x);
}

// Cross flow with both streams unmixed (a radiator core), the standard
// approximation of Incropera & DeWitt, Table 11.3.
inline double crossflowUnmixed(double ntu, double cr) {
  if (cr < 1e-9) return reservoir(ntu);
  if (!(ntu > 0)) return 0.0;
  // NTU^0.78 = NTU / NTU^0.22: one power instead of two (radiators are
  // evaluated at every right-hand side).
  const double root = std::pow(ntu, 0.22);
  return 1.0 - std::exp(root / cr * (std::exp(-cr * (ntu / root)) - 1.0));
}

// Heat from a lumped mass at tSource into coolant with capacity rate c
// entering at tIn: epsilon-NTU on the inflow. A stagnant element (c = 0)
// exchanges with its own temperature at the full UA.
inline double fromMass(double ua, double c, double tSource, double tIn, double tElement) {
  if (c <= 0) return ua * (tSource - tElement);
  return reservoir(ua / c) * c * (tSource - tIn);
}

}  // namespace tmsarch::effectiveness
