#include <benchmark/benchmark.h>

#include <vector>

#include "core/sim/devices/HeatPumpCycle.h"
#include "core/sim/devices/R1234yf.h"

namespace tmsarch {
namespace {

struct Input {
  double demand;
  ExchangerSide condenser, evaporator;
};

// Inputs spread over the operating range the thermal model visits (condenser
// inlet -20..60 degC, chiller inlet -25..40 degC, 50..3000 W/K, demand
// 0.05..1), cycled so that no two consecutive calls repeat.
std::vector<Input> spreadInputs() {
  std::vector<Input> inputs;
  const double g[] = {50, 200, 800, 3000};
  for (int i = 0; i < 1024; ++i) {
    const double a = (i * 37 % 101) / 100.0, b = (i * 61 % 97) / 96.0, c = (i * 13 % 89) / 88.0;
    inputs.push_back({0.05 + 0.95 * c, {g[i % 4], -20 + 80 * a}, {g[(i / 4) % 4], -25 + 65 * b}});
  }
  return inputs;
}

void SolveHeatPumpSpread(benchmark::State& state) {
  const CompressorParameters p;
  const std::vector<Input> inputs = spreadInputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const Input& in = inputs[i++ & 1023];
    benchmark::DoNotOptimize(solveHeatPump(p, in.demand, in.condenser, in.evaporator));
  }
}
BENCHMARK(SolveHeatPumpSpread);

// A typical heating point: speed-limited, lift about 40 K.
void SolveHeatPumpHeating(benchmark::State& state) {
  const CompressorParameters p;
  double demand = 0.6;
  for (auto _ : state) {
    demand = demand > 0.9 ? 0.6 : demand + 1e-4;
    benchmark::DoNotOptimize(solveHeatPump(p, demand, {800, 40}, {800, -10}));
  }
}
BENCHMARK(SolveHeatPumpHeating);

// Power-limited: every root search runs.
void SolveHeatPumpPowerLimited(benchmark::State& state) {
  CompressorParameters p;
  p.max_power_W = 1500;
  double inlet = 20;
  for (auto _ : state) {
    inlet = inlet > 30 ? 20 : inlet + 1e-3;
    benchmark::DoNotOptimize(solveHeatPump(p, 1.0, {3000, inlet}, {3000, 20}));
  }
}
BENCHMARK(SolveHeatPumpPowerLimited);

void SaturationLookup(benchmark::State& state) {
  double t = -40;
  for (auto _ : state) {
    t = t > 80 ? -40 : t + 0.37;
    benchmark::DoNotOptimize(r1234yf::saturationLogs(t));
  }
}
BENCHMARK(SaturationLookup);

}  // namespace
}  // namespace tmsarch

BENCHMARK_MAIN();
