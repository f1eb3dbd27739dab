#include "core/hydraulics/ElementLaw.h"

#include <cmath>
#include <numbers>

#include "core/model/Units.h"

namespace tmsarch {

double ElementLaw::flowFor(double drive) const {
  const double s = std::abs(drive);
  double q;
  if (K <= 0) {
    q = s / R;
  } else {
    // K q^2 + R q - s = 0, written to avoid cancellation for small s.
    q = 2.0 * s / (R + std::sqrt(R * R + 4.0 * K * s));
  }
  return drive < 0 ? -q : q;
}

double ElementLaw::pumpHead(double q) const {
  return head - pumpShutoffKTerm * q * std::abs(q);
}

double dynamicPressureFactor(const Project& project) {
  const double d = project.parameters.lines.bore_mm * 1e-3;
  const double area = std::numbers::pi * d * d / 4.0;
  return project.parameters.coolant.density_kg_per_m3 / (2.0 * area * area);
}

ElementLaw elementLaw(const Project& project, const PlantElement& element, bool activePump, double headFraction) {
  const auto& par = project.parameters;
  const double dyn = dynamicPressureFactor(project);
  const double boreM = par.lines.bore_mm * 1e-3;
  ElementLaw law;
  law.R = par.losses.laminar_kPa_per_Lpm * 1e3 / kCubicMetresPerSecondPerLitrePerMinute;
  double zeta = element.fittingK;  // loss coefficient on the bore
  switch (element.kind) {
    case ElementKind::Line:
    case ElementKind::Connector: zeta += par.lines.friction_factor * element.length_m / boreM; break;
    case ElementKind::Valve: zeta += par.losses.open_valve; break;
    case ElementKind::Component: {
      const Component& c = project.components.at(element.component);
      const double qNom = toCubicMetresPerSecond(c.param("flow_nominal_Lpm"));
      law.K += c.param("dp_nominal_kPa") * 1e3 / (qNom * qNom);
      break;
    }
    case ElementKind::Pump: {
      if (activePump) {
        const PumpSpec& pump = project.components.at(element.component).pump.value();
        const double qMax = toCubicMetresPerSecond(pump.max_flow_Lpm);
        law.pumpShutoffKTerm = pump.head_kPa * 1e3 / (qMax * qMax);
        law.head = headFraction * pump.head_kPa * 1e3;
        law.K += law.pumpShutoffKTerm;
      } else {
        zeta += kInactivePumpLossCoefficient;
      }
      break;
    }
  }
  law.K += zeta * dyn;
  return law;
}

}  // namespace tmsarch
