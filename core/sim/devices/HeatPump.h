#pragma once

#include <limits>

#include <vector>

#include "core/model/SimulationParameters.h"
#include "core/sim/devices/HeatPumpCycle.h"
#include "core/sim/devices/StateRegistry.h"

namespace tmsarch {

// The compressor of the project's heat-pump parameters.
CompressorParameters compressorParameters(const HeatPumpParameters& p);

// The vapour-compression heat pump as a device (docs/method.md#heat-pump):
// one refrigerant cycle condensing in every LCC and evaporating in every
// chiller of the plant. Each exchanger passes epsilon-NTU heat between the
// refrigerant at saturation and its coolant; the cycle's T_c and
// T_e follow from the compressor and both balances (HeatPumpCycle). The
// compressor is off while either side has no coolant flow.
class HeatPump : public ThermalDevice {
 public:
  struct Exchanger {
    int element;
    double ua_W_per_K;
  };

  HeatPump(const HeatPumpParameters& p, std::vector<Exchanger> condensers, std::vector<Exchanger> chillers,
           const CoolantNetwork& coolant);

  void setMode(const ModeConditions& conditions, const PlantMode& mode) override;
  void evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const override;
  void declareDependencies(SparsityBuilder& sparsity) const override;

  void setDemand(double demand) { demand_ = demand; }
  double demand() const { return demand_; }
  bool available() const { return available_; }
  // The coolant cells the cycle's operating point depends on.
  const std::vector<int>& inputCells() const { return inputCells_; }
  // The operating point at state y (junctions mixed).
  HeatPumpPoint operatingPoint(const double* y) const;

 private:
  double conductance(const Exchanger& x) const;
  ExchangerSide side(const std::vector<Exchanger>& exchangers, const std::vector<double>& conductances,
                     const double* y) const;

  CompressorParameters compressor_;
  std::vector<Exchanger> condensers_, chillers_;
  const CoolantNetwork& coolant_;
  double demand_ = 0;
  bool available_ = false;
  std::vector<int> inputCells_;  // the exchangers' coolant cells
  // Each exchanger's conductance at the mode's flows: fixed within a mode.
  std::vector<double> condenserConductance_, chillerConductance_;
  // The last operating point where the speed was the request: the next one,
  // a right-hand side later, lies within millikelvin of it, which saves the
  // search most of its property evaluations (solveHeatPump's hint).
  mutable HeatPumpHint hint_;
};

}  // namespace tmsarch
