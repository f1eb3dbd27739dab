#include "core/sim/devices/PumpWork.h"

namespace tmsarch {

PumpWork::PumpWork(const Project& project, const PlantNetwork& plant, const CoolantNetwork& coolant)
    : project_(project), plant_(plant), coolant_(coolant) {}

void PumpWork::setHydraulics(const HydraulicSolution& h) {
  heatIntoCell_.clear();
  electric_ = 0;
  for (std::size_t e = 0; e < h.pumpPower_W.size(); ++e) {
    const double p = h.pumpPower_W[e];
    if (p <= 0) continue;
    electric_ += p;
    const double efficiency = project_.components[plant_.elements[e].component].pump->efficiency;
    heatIntoCell_.emplace_back(coolant_.firstCell(static_cast<int>(e)), p * efficiency);
  }
}

double PumpWork::hydraulic_W() const {
  double w = 0;
  for (const auto& [cell, p] : heatIntoCell_) w += p;
  return w;
}

void PumpWork::evaluate(const double*, const DeviceInputs&, DeviceOutputs& out) const {
  for (const auto& [cell, p] : heatIntoCell_) {
    out.heat[cell] += p;
    (*out.boundary)[static_cast<int>(BoundaryChannel::PumpWork)] += p;
  }
}

void PumpWork::declareDependencies(SparsityBuilder&) const {}

}  // namespace tmsarch
