#include <benchmark/benchmark.h>

#include <chrono>

#include "enumerate/Enumerator.h"
#include "model/ProjectFile.h"
#include "plant/PlantBuilder.h"
#include "sim/Simulator.h"
#include "valves/ValvePlacer.h"

namespace tmsarch {
namespace {

struct Setup {
  Project project = defaultProject();
  Architecture arch;
  PlantNetwork plant;
  Setup() {
    std::vector<int> sequence;
    for (const auto& m : project.modes) sequence.push_back(m.number);
    arch = architectureFromSequence(project, sequence, BranchPolicy::First);
    placeValves(project, arch);
    plant = buildPlant(project, arch);
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

// All default scenarios (12 fixed of 600 s + the 1800 s dynamic test = 2.5
// simulated hours) of one enumerated architecture.
void AllDefaultScenarios(benchmark::State& state) {
  const Setup& s = setup();
  double simulated = 0, rhs = 0, steps = 0;
  for (auto _ : state) {
    for (const Scenario& sc : s.project.scenarios) {
      const ScenarioResult r = simulateScenario(s.project, s.arch, s.plant, sc, defaultDriveCycle());
      if (!r.ok) state.SkipWithError(r.error.c_str());
      simulated += sc.duration_s;
      rhs += static_cast<double>(r.rhsEvaluations);
      steps += static_cast<double>(r.solverSteps);
      benchmark::DoNotOptimize(r.energy_kWh);
    }
  }
  state.counters["simulated_s"] = benchmark::Counter(simulated, benchmark::Counter::kAvgIterations);
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["rhs_per_sim_s"] = rhs / simulated;
  state.counters["steps_per_sim_s"] = steps / simulated;
}
BENCHMARK(AllDefaultScenarios)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void DynamicWinter(benchmark::State& state) {
  const Setup& s = setup();
  const Scenario& sc = *s.project.findScenario("dynamic-winter");
  for (auto _ : state) {
    const ScenarioResult r = simulateScenario(s.project, s.arch, s.plant, sc, defaultDriveCycle());
    benchmark::DoNotOptimize(r.energy_kWh);
  }
}
BENCHMARK(DynamicWinter)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tmsarch

BENCHMARK_MAIN();
