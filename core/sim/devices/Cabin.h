#pragma once

#include "core/model/Component.h"
#include "core/sim/devices/StateRegistry.h"

namespace tmsarch {

// The passenger cabin and its coolant-to-air exchanger (docs/method.md#cabin):
// cabin air, interior (seats, trim, dashboard) and body-shell lumps; the
// blower draws a mix of recirculated and fresh air through the exchanger
// (counterflow epsilon-NTU on C_min); the shell loses heat to ambient
// through a UA that rises with speed; occupants heat the air, the sun the
// interior.
class Cabin : public ThermalDevice {
 public:
  struct Parameters {
    double hxUa_W_per_K = 0;
    double blower_kg_per_s = 0;
    double freshShare = 0;
    double airCapacity_J_per_K = 0;
    double interiorCapacity_J_per_K = 0;
    double airInterior_W_per_K = 0;
    double shellCapacity_J_per_K = 0;
    double airShell_W_per_K = 0;
    double envelopeUa_W_per_K = 0;
    double envelopeUaPerKmh = 0;
    double occupant_W = 0;
    static Parameters of(const Component& c, double airDensity_kg_per_m3);
  };

  Cabin(const Parameters& p, const CoolantNetwork& coolant, int element, double initial_C, StateRegistry& states);

  void evaluate(const double* y, const DeviceInputs& in, DeviceOutputs& out) const override;
  void declareDependencies(SparsityBuilder& sparsity) const override;
  int airState() const { return air_; }

 private:
  Parameters p_;
  const CoolantNetwork& coolant_;
  int element_;
  int air_;  // air, interior, shell
};

}  // namespace tmsarch
