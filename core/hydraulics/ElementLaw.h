#pragma once

#include "core/model/Project.h"
#include "core/plant/PlantNetwork.h"

namespace tmsarch {

// Hydraulic law of one plant element (docs/method.md#hydraulics), written as the drive it
// needs: p_from - p_to + head = K*q*|q| + R*q, with an active pump's curve
// H0*(1 - (q/qmax)^2) folded in as head = H0 and an extra K of H0/qmax^2.
// For reverse flow through a running pump the quadratic term keeps its sign
// (q*|q|), so the law stays strictly monotonic and Newton cannot stall on it.
struct ElementLaw {
  double K = 0;     // Pa / (m3/s)^2
  double R = 0;     // Pa / (m3/s), laminar regularisation
  double head = 0;  // Pa, shut-off head of an active pump in from -> to direction

  // Flow for a given drive s = p_from - p_to + head (the exact inverse).
  double flowFor(double drive) const;
  // d(flow)/d(drive) at the flow q.
  double conductanceAt(double q) const { return 1.0 / (2.0 * K * (q < 0 ? -q : q) + R); }
  // Pump head H(q) of an active pump (zero otherwise).
  double pumpHead(double q) const;
  double pumpShutoffKTerm = 0;  // H0/qmax^2 part of K (active pumps only)
};

// Loss coefficient of an inactive pump used as an open bypass; documented in
// resources/calibration.md.
constexpr double kInactivePumpLossCoefficient = 1.0;

// `headFraction` scales an active pump's shut-off head: a pump run below its
// rated speed n0 at n has, by the affinity laws, H0 (n/n0)^2 and a shut-off
// flow qmax (n/n0), so its curve keeps the same H0/qmax^2 and is shifted down
// (docs/method.md#tuning); a lower head gives less flow.
ElementLaw elementLaw(const Project& project, const PlantElement& element, bool activePump, double headFraction = 1.0);

// Dynamic pressure factor rho/(2 A^2) of the line bore: a loss coefficient
// times this is a K in Pa/(m3/s)^2.
double dynamicPressureFactor(const Project& project);

}  // namespace tmsarch
