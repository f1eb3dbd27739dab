#include "core/model/ClimatePresets.h"

#include <algorithm>
#include <cmath>

#include "core/model/Diagnostic.h"

namespace tmsarch {
namespace {

// Rules of docs/method.md#test-cases, with their reasons there.
constexpr double kCoolingAbove_C = 20;        // the mode tables' summer/winter split
constexpr double kHeatingSetpoint_C = 20;     // the paper's winter setpoint
constexpr double kCoolingSetpoint_C = 22;     // the paper's summer setpoint
constexpr double kHotSolar_W = 600;           // the paper's summer solar load on the cabin
constexpr double kInsideBand_K = 1;           // how far inside a band a start outside it is moved
constexpr double kFixedDuration_s = 600;      // the paper's 10-minute fixed tests
constexpr double kChargingDuration_s = 1800;  // a 30-minute fast-charging stop
constexpr double kDynamicDuration_s = 1800;   // the default dynamic test's 30 minutes

// Where a component soaked at `soak` starts so that the mode applies: at the
// soak temperature when it lies strictly inside the band, else 1 K inside the
// band edge nearest to it. A start on an edge would sit in two modes' bands
// at once (bands are inclusive).
double startInside(const Band& band, double soak) {
  if (soak > band.lo && soak < band.hi) return soak;
  return soak <= band.lo ? band.lo + kInsideBand_K : band.hi - kInsideBand_K;
}

Scenario soakedAt(int ambient_C) {
  Scenario s;
  s.ambient_C = ambient_C;
  s.cabin0_C = ambient_C;
  s.battery0_C = ambient_C;
  s.drivetrain0_C = ambient_C;
  const bool cooling = ambient_C > kCoolingAbove_C;
  s.cabinSetpoint_C = cooling ? kCoolingSetpoint_C : kHeatingSetpoint_C;
  s.solar_W = cooling ? kHotSolar_W : 0.0;
  s.weight = 1.0;
  return s;
}

}  // namespace

const std::vector<int>& climatePresets() {
  static const std::vector<int> presets{-20, -10, 0, 35, 45};
  return presets;
}

std::string climateLabel(int ambient_C) {
  if (ambient_C == 0) return "0C";
  return (ambient_C < 0 ? "minus" : "plus") + std::to_string(std::abs(ambient_C)) + "C";
}

std::vector<Scenario> climateSuite(const Project& project, int ambient_C, const std::string& cycle) {
  const auto& presets = climatePresets();
  if (std::find(presets.begin(), presets.end(), ambient_C) == presets.end())
    throw InputError(Diagnostic{"--climate", std::to_string(ambient_C), "no climate preset for this temperature",
                                "use one of -20, -10, 0, 35, 45 (degC)"});
  const std::string label = climateLabel(ambient_C);
  std::vector<Scenario> fixed, charging;
  for (const Mode& m : project.modes) {
    const ModeConditions& c = m.conditions;
    if (!c.ambient_C.contains(ambient_C)) continue;
    Scenario s = soakedAt(ambient_C);
    s.kind = Scenario::Kind::Fixed;
    s.mode = m.number;
    s.cycle = cycle;
    s.battery0_C = startInside(c.battery_C, ambient_C);
    s.drivetrain0_C = startInside(c.drivetrain_C, ambient_C);
    if (c.vehicle == VehicleState::Charging) {
      s.name = label + "-charging-mode-" + std::to_string(m.number);
      s.duration_s = kChargingDuration_s;
      charging.push_back(s);
    } else {
      s.name = label + "-fixed-mode-" + std::to_string(m.number);
      s.duration_s = kFixedDuration_s;
      fixed.push_back(s);
    }
  }
  Scenario dynamic = soakedAt(ambient_C);
  dynamic.name = label + "-dynamic";
  dynamic.kind = Scenario::Kind::Dynamic;
  dynamic.cycle = cycle;
  dynamic.duration_s = kDynamicDuration_s;
  std::vector<Scenario> suite = std::move(fixed);
  suite.insert(suite.end(), charging.begin(), charging.end());
  suite.push_back(dynamic);
  return suite;
}

Project withScenarios(Project project, const std::vector<Scenario>& scenarios) {
  for (const Scenario& s : scenarios) {
    auto same = std::find_if(project.scenarios.begin(), project.scenarios.end(),
                             [&](const Scenario& existing) { return existing.name == s.name; });
    if (same != project.scenarios.end())
      *same = s;
    else
      project.scenarios.push_back(s);
  }
  return project;
}

}  // namespace tmsarch
