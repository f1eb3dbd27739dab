#pragma once

#include <cstdint>

namespace tmsarch {

// Relative spreads of the uncertain parameters (docs/method.md#robust-front):
// a spread s lets every parameter of its class vary by a factor drawn
// uniformly from [1 - s, 1 + s]. The defaults and their reasons are in
// resources/calibration.md.
struct ParameterSpreads {
  double ua = 0.10;                    // every component UA (*ua*_W_per_K) and the line loss UA
  double mass = 0.05;                  // vehicle mass and battery pack mass
  double heat_capacity = 0.10;         // lumped heat capacities (*_J_per_K) of the components
  double pump_head = 0.10;             // shut-off head of every pump
  double heat_pump_efficiency = 0.10;  // peak isentropic efficiency of the compressor
  bool operator==(const ParameterSpreads&) const = default;
};

// The robust front: `samples` perturbed parameter sets drawn from `seed`;
// 0 samples: no robustness analysis.
struct UncertaintySettings {
  int samples = 0;
  std::uint64_t seed = 1;
  ParameterSpreads spreads;
  bool operator==(const UncertaintySettings&) const = default;
};

}  // namespace tmsarch
