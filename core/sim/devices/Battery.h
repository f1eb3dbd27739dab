#pragma once

#include "core/model/Component.h"
#include "core/model/SimulationParameters.h"
#include "core/sim/devices/StateRegistry.h"

namespace tmsarch {

// A battery pack (docs/method.md#battery): one lumped temperature with the
// heat capacity of pack mass x specific heat, Joule heat I^2 R(T), a cold
// plate to its coolant element (epsilon-NTU on the inflow), a small loss to
// ambient, and its state of charge.
class Battery : public ThermalDevice {
 public:
  struct Parameters {
    double capacity_kWh = 0;
    double voltage_V = 0;
    double r25_Ohm = 0;
    double beta_K = 0;
    double heatCapacity_J_per_K = 0;  // pack_mass_kg x specific_heat_J_per_kgK
    double plateUa_W_per_K = 0;
    double ambientUa_W_per_K = 0;
    static Parameters of(const Component& c);
  };

  // share: this pack's share of the total capacity (loads split by it).
  Battery(const Parameters& p, double share, const ChargingParameters& charging, const CoolantNetwork& coolant,
          int element, double initial_C, double initialSoc, StateRegistry& states);

  void evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const override;
  void declareDependencies(SparsityBuilder& sparsity) const override;

  int temperatureState() const { return state_; }
  int socState() const { return soc_; }
  double share() const { return share_; }
  // Charger power at the pack terminals at a state of charge.
  double chargePower_W(double soc) const;
  // Columns the pack's electric load depends on (the heat pump's inputs).
  void setElectricColumns(std::vector<int> columns) { electricColumns_ = std::move(columns); }

 private:
  Parameters p_;
  double share_;
  ChargingParameters charging_;
  const CoolantNetwork& coolant_;
  int element_;
  int state_, soc_;
  std::vector<int> electricColumns_;
};

}  // namespace tmsarch
