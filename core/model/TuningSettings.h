#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tmsarch {

struct Project;

// What the inner loop may change about an architecture's control
// (docs/method.md#tuning).
enum class TunableKind {
  PumpHead,           // a driving pump's shut-off head in one mode, as a fraction of its rated head
  BatteryHeatSupply,  // parameters.control.battery_heat_supply_C, degC
  BatteryCoolSupply,  // parameters.control.battery_cool_supply_C, degC
};

std::string_view tunableKindName(TunableKind kind);
std::optional<TunableKind> tunableKindFromName(std::string_view name);

// One quantity the inner loop tunes within [lower, upper], starting from the
// nominal value.
struct TunableQuantity {
  TunableKind kind = TunableKind::PumpHead;
  int mode = 0;      // PumpHead: the mode number
  std::string pump;  // PumpHead: the id of the pumped component that drives a group in that mode
  double lower = 0;
  double upper = 0;
  // Where the optimiser starts; unset, the value the nominal study runs with
  // (studiedValue).
  std::optional<double> nominal;
  bool operator==(const TunableQuantity&) const = default;
};

// The project's "tuning" section. Nothing is tuned unless the project
// declares quantities and the study is asked to tune (`enabled`, or
// `tmsarch-cli study --tune` for one run).
struct TuningSettings {
  bool enabled = false;
  // Evaluations of the objective per architecture, the nominal one included;
  // each evaluation simulates the objective scenarios once.
  int budget = 40;
  // Tuned are the Pareto front and this many non-dominated ranks after it.
  int ranksBeyondFront = 2;
  std::vector<TunableQuantity> quantities;
  bool operator==(const TuningSettings&) const = default;
};

// The value the nominal study runs with: 1 for a pump's head fraction (its
// rated curve), the control parameter for a supply setpoint.
double studiedValue(const Project& project, const TunableQuantity& quantity);
// Where the optimiser starts: the stated nominal, else studiedValue.
double nominalValue(const Project& project, const TunableQuantity& quantity);
// "pump_head mode 1 LCC", "battery_heat_supply_C": how a quantity is named
// in the results and the report.
std::string tunableLabel(const TunableQuantity& quantity);

}  // namespace tmsarch
