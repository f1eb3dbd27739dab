#include <cmath>
#include <vector>

#include "core/sim/DriveCycle.h"

namespace tmsarch {
namespace {

// A synthetic aggressive cycle built to the published statistics of the EPA
// US06 schedule (596 s, 12.8 km, mean 77.9 km/h, max 129.2 km/h, max
// acceleration 3.78 m/s^2, four stops). It is a stand-in, not the official
// data: studies should load the EPA file. Each phase either holds the speed
// for a number of seconds or ramps to a target speed at a constant rate;
// sampled at 1 Hz.
struct Phase {
  double targetKmh;  // < 0: hold
  double rate;       // m/s^2 for a ramp, seconds for a hold
};
constexpr double kHold = -1;

constexpr Phase kPhases[] = {
    // urban start with a hard launch and two stops
    {kHold, 8},
    {72, 3.78},
    {kHold, 14},
    {0, 3.0},
    {kHold, 12},
    {88, 2.6},
    {kHold, 24},
    {0, 3.1},
    {kHold, 12},
    // highway: up to the peak speed, long cruise, one stop
    {105, 2.2},
    {kHold, 20},
    {129.2, 1.0},
    {kHold, 26},
    {106, 0.8},
    {kHold, 150},
    {120, 0.6},
    {kHold, 70},
    {0, 2.4},
    {kHold, 14},
    // suburban rolling section and the last stop
    {80, 2.8},
    {kHold, 18},
    {45, 1.5},
    {kHold, 30},
    {62, 1.2},
    {kHold, 30},
    {40, 1.4},
    {kHold, 20},
    {0, 3.0},
    {kHold, 11},
    {64, 2.4},
    {kHold, 12},
    {0, 2.6},
};

DriveCycle synthesise() {
  DriveCycle c;
  c.name = "default (stand-in for US06)";
  c.standIn = true;
  std::vector<double> v{0.0};
  for (const Phase& p : kPhases) {
    if (p.targetKmh < 0) {
      for (int i = 0; i < static_cast<int>(p.rate); ++i) v.push_back(v.back());
      continue;
    }
    const double target = p.targetKmh / 3.6;
    while (std::abs(v.back() - target) > 1e-9) {
      const double step = std::min(p.rate, std::abs(target - v.back()));
      v.push_back(v.back() + (target > v.back() ? step : -step));
    }
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    c.time_s.push_back(static_cast<double>(i));
    c.speed_mps.push_back(v[i]);
  }
  return c;
}

}  // namespace

const DriveCycle& defaultDriveCycle() {
  static const DriveCycle cycle = synthesise();
  return cycle;
}

}  // namespace tmsarch
