#pragma once

#include <vector>

#include "core/sim/devices/ThermalDevice.h"

namespace tmsarch {

// Hands out state indices to the coolant cells and the devices, in order.
class StateRegistry {
 public:
  int add(LumpSpec spec) {
    lumps_.push_back(std::move(spec));
    return static_cast<int>(lumps_.size()) - 1;
  }
  const std::vector<LumpSpec>& lumps() const { return lumps_; }
  int size() const { return static_cast<int>(lumps_.size()); }

 private:
  std::vector<LumpSpec> lumps_;
};

}  // namespace tmsarch
