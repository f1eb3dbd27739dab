// Valve placement and independent verification of every unique architecture
// of the default 150-sequence run (docs/method.md#valve-placement, docs/method.md#verification). The enumeration runs
// once, outside the timed loops; each iteration handles all architectures.
#include <benchmark/benchmark.h>

#include "core/enumerate/Enumerator.h"
#include "core/model/ProjectFile.h"
#include "core/valves/ValvePlacer.h"
#include "core/valves/ValveProblem.h"
#include "core/valves/ValveSearch.h"
#include "core/verify/Verifier.h"

namespace tmsarch {
namespace {

const std::vector<Architecture>& enumerated() {
  static const std::vector<Architecture> archs = [] {
    EnumerationOptions options = enumerationOptions(defaultProject().study);
    options.sequences = 150;
    options.threads = 1;
    return enumerateArchitectures(defaultProject(), options).architectures;
  }();
  return archs;
}

const std::vector<Architecture>& placed() {
  static const std::vector<Architecture> archs = [] {
    std::vector<Architecture> out = enumerated();
    for (auto& a : out) placeValves(defaultProject(), a);
    return out;
  }();
  return archs;
}

void BM_PlaceValvesAll(benchmark::State& state) {
  const auto& archs = enumerated();
  for (auto _ : state) {
    for (Architecture a : archs) {
      placeValves(defaultProject(), a);
      benchmark::DoNotOptimize(a.complexity.valves);
    }
  }
  state.counters["architectures"] = static_cast<double>(archs.size());
}

// The exact search alone, with the number of search nodes it visits.
void BM_MinimumValveSearch(benchmark::State& state) {
  const auto& archs = enumerated();
  const auto method = static_cast<ValveSearchMethod>(state.range(0));
  std::int64_t nodes = 0, valves = 0, bound = 0;
  for (auto _ : state) {
    nodes = valves = bound = 0;
    for (const Architecture& a : archs) {
      const ValveSearchResult r = findMinimumValves(defaultProject(), makeValveProblem(defaultProject(), a), method);
      nodes += r.nodesVisited;
      valves += static_cast<std::int64_t>(r.valves.size());
      bound += r.rootLowerBound;
    }
  }
  state.counters["search_nodes"] = static_cast<double>(nodes);
  state.counters["valves"] = static_cast<double>(valves);
  state.counters["root_bounds"] = static_cast<double>(bound);
}

void BM_VerifyAll(benchmark::State& state) {
  const auto& archs = placed();
  VerificationOptions options;
  options.hydraulics = state.range(0) != 0;
  for (auto _ : state) {
    int ok = 0;
    for (const Architecture& a : archs) ok += verifyArchitectureWith(defaultProject(), a, options).ok();
    if (ok != static_cast<int>(archs.size())) state.SkipWithError("an architecture failed verification");
  }
  state.counters["architectures"] = static_cast<double>(archs.size());
}

void BM_PlaceAndVerifyAll(benchmark::State& state) {
  const auto& archs = enumerated();
  for (auto _ : state) {
    int ok = 0;
    for (Architecture a : archs) {
      placeValves(defaultProject(), a);
      ok += verifyArchitecture(defaultProject(), a).ok();
    }
    if (ok != static_cast<int>(archs.size())) state.SkipWithError("an architecture failed verification");
  }
  state.counters["architectures"] = static_cast<double>(archs.size());
}

BENCHMARK(BM_PlaceValvesAll)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MinimumValveSearch)
    ->Arg(static_cast<int>(ValveSearchMethod::ImplicitHittingSet))
    ->Arg(static_cast<int>(ValveSearchMethod::WitnessBranchAndBound))
    ->ArgNames({"method"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VerifyAll)->Arg(0)->Arg(1)->ArgNames({"hydraulics"})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaceAndVerifyAll)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tmsarch

BENCHMARK_MAIN();
