#pragma once

#include "core/model/Component.h"
#include "core/sim/devices/StateRegistry.h"

namespace tmsarch {

// A coolant-to-air radiator (docs/method.md#radiators): cross-flow
// epsilon-NTU between the coolant and the air the fan and the ram pressure
// drive through the core. The air has its own capacity rate, and the UA
// rises with the air flow as the air-side film coefficient does.
class Radiator : public ThermalDevice {
 public:
  struct Parameters {
    double uaNominal_W_per_K = 0;
    double airNominal_kg_per_s = 0;
    double uaExponent = 0;
    double fanAir_kg_per_s = 0;
    double ramArea_m2 = 0;
    static Parameters of(const Component& c);
  };

  Radiator(const Parameters& p, double airDensity_kg_per_m3, const CoolantNetwork& coolant, int component, int element);

  void setMode(const ModeConditions& conditions, const PlantMode& mode) override;
  void evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const override;
  void declareDependencies(SparsityBuilder& sparsity) const override;
  bool fanOn() const { return fanOn_; }
  // Air mass flow through the core at a vehicle speed.
  double airFlow_kg_per_s(double speed_mps) const;

 private:
  Parameters p_;
  double airDensity_;
  const CoolantNetwork& coolant_;
  int component_, element_;
  bool fanOn_ = false;
};

}  // namespace tmsarch
