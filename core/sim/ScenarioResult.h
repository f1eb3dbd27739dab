#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/Scenario.h"

namespace tmsarch {

// 1 Hz samples of a run (SPEC 7.7); column names carry units ("T_cabin_C").
struct TimeSeries {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // rows[i][j]: sample i of column j
};

// Metrics of one architecture in one scenario (SPEC 9).
struct ScenarioResult {
  std::string scenario;
  Scenario::Kind kind = Scenario::Kind::Fixed;
  int mode = 0;  // fixed tests
  bool ok = false;
  std::string error;  // reason when !ok

  double deltaT_cabin_K = 0;
  double deltaT_battery_K = 0;
  double batteryRise_K = 0;
  double energy_kWh = 0;          // compressor + pumps (paper Eq. 6) + electric coolant heaters
  std::optional<double> tHeat_s;  // first time the cabin passes T_comfort
  std::vector<int> modesVisited;  // mode numbers in order
  double fanEnergy_kWh = 0;
  double meanCop = 0;
  double energyBalanceResidual = 0;  // relative to the energy moved
  double energyMoved_kWh = 0;        // sum of the magnitudes of every boundary heat flow
  double compressorEnergy_kWh = 0;
  double pumpEnergy_kWh = 0;
  double heaterEnergy_kWh = 0;  // electric coolant heaters (counted in energy_kWh)
  double tComfort_C = 0;        // T0 + 0.9 (T_set - T0)
  long rhsEvaluations = 0;      // solver cost, for benchmarks
  long solverSteps = 0;
  TimeSeries series;
};

}  // namespace tmsarch
