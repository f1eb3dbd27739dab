// Enumeration speed (docs/method.md#enumeration): the paper-sized sampling run, sampling
// throughput per thread count, and the exhaustive search on a mode subset.
// Discovery curves to 100,000 sequences and the bounded exhaustive search
// on all 13 modes are CLI runs (tmsarch-cli enumerate), not benchmarks.
#include <benchmark/benchmark.h>

#include "core/enumerate/Enumerator.h"
#include "core/model/ProjectFile.h"

namespace tmsarch {
namespace {

void BM_Sample150WithDedup(benchmark::State& state) {
  EnumerationOptions o;  // 150 sequences, policy random, seed 1
  o.threads = 1;
  std::size_t unique = 0;
  for (auto _ : state) {
    auto r = enumerateArchitectures(defaultProject(), o);
    unique = r.architectures.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["unique"] = static_cast<double>(unique);
}
BENCHMARK(BM_Sample150WithDedup)->Unit(benchmark::kMillisecond);

void BM_SamplingThroughput(benchmark::State& state) {
  EnumerationOptions o;
  o.sequences = 2000;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(enumerateArchitectures(defaultProject(), o));
  state.SetItemsProcessed(state.iterations() * o.sequences);  // items/s = sequences/s
}
BENCHMARK(BM_SamplingThroughput)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ExhaustiveModes1_5_12(benchmark::State& state) {
  Project p = defaultProject();
  p.modes.clear();
  for (int n : {1, 5, 12}) p.modes.push_back(defaultProject().modes[defaultProject().modeIndex(n)]);
  EnumerationOptions o;
  o.exhaustive = true;
  o.policy = BranchPolicy::All;
  std::int64_t states = 0;
  for (auto _ : state) {
    auto r = enumerateArchitectures(p, o);
    states = r.statesExplored;
    benchmark::DoNotOptimize(r);
  }
  state.counters["states"] = static_cast<double>(states);
}
BENCHMARK(BM_ExhaustiveModes1_5_12)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tmsarch

BENCHMARK_MAIN();
