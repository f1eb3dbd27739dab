// Per-architecture cost of the study pipeline at 100 to 10,000
// architectures (docs/method.md#files): does time or memory per
// architecture grow with the number of architectures?
//
// The architectures are the default project's, enumerated once and repeated
// under new ids up to N; valve placement, verification and plant building
// are the real stages. The simulator is replaced by a stand-in that returns
// a copy of one real run (the default architecture in a 600 s fixed-mode
// test, its summary time series included), since a simulation costs the
// same for the first architecture as for the ten-thousandth and would only
// hide what grows. Counters:
//   s_per_arch          wall time of runStudy / N
//   heap_B_per_arch     heap in use (mallinfo2) after the run, with the
//                       results still held, minus before, / N
//   rss_B_per_arch      the same for the resident set size
// "Streamed" hands each series to a file in DIR/timeseries as it is
// simulated (what tmsarch-cli study does); "Held" keeps them in the results
// (the earlier behaviour), run only up to 1,000 architectures.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "core/model/ProjectFile.h"
#include "core/study/ResultsFiles.h"
#include "core/study/Study.h"
#include "core/study/StudyStages.h"

namespace tmsarch {
namespace {

namespace fs = std::filesystem;

// One fixed-mode test keeps the files of 10,000 architectures to about a
// gigabyte.
Project benchProject() {
  Project p = defaultProject();
  for (const Scenario& s : p.scenarios)
    if (s.kind == Scenario::Kind::Fixed) {
      p.scenarios = {s};
      break;
    }
  return p;
}

struct Recorded {
  Project project = benchProject();
  std::vector<Architecture> architectures;
  ScenarioResult run;
  Recorded() {
    const StudyStages real = defaultStudyStages();
    EnumerationOptions eo;
    eo.sequences = 150;
    eo.seed = project.study.seed;
    eo.threads = 1;
    architectures = real.enumerate(project, eo, {}, nullptr).architectures;
    Architecture arch = architectures.front();
    real.placeValves(project, arch);
    const PlantNetwork plant = real.buildPlant(project, arch);
    run = real.simulate(project, arch, plant, project.scenarios.front(), real.loadCycle("default"), nullptr);
  }
};

const Recorded& recorded() {
  static const Recorded r;
  return r;
}

StudyStages standInStages(int count) {
  StudyStages s = defaultStudyStages();
  s.enumerate = [count](const Project&, const EnumerationOptions&, const ProgressCallback&, const CancelFlag*) {
    const std::vector<Architecture>& found = recorded().architectures;
    EnumerationResult r;
    for (int k = 0; k < count; ++k) {
      Architecture a = found[static_cast<std::size_t>(k) % found.size()];
      char id[24];
      std::snprintf(id, sizeof id, "arch-%05d", k + 1);
      a.id = id;
      r.architectures.push_back(std::move(a));
      r.discovery.push_back({k + 1, k + 1});
    }
    r.sequencesExplored = count;
    return r;
  };
  s.simulate = [](const Project&, const Architecture&, const PlantNetwork&, const Scenario&, const DriveCycle&,
                  const CancelFlag*) { return recorded().run; };
  return s;
}

long residentBytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * ::sysconf(_SC_PAGESIZE);
}

double heapInUse() {
  return static_cast<double>(mallinfo2().uordblks);
}

void runAtScale(benchmark::State& state, bool streamed) {
  const int count = static_cast<int>(state.range(0));
  const Recorded& r = recorded();
  const fs::path dir = fs::temp_directory_path() / ("tmsarch-scale-bench-" + std::to_string(::getpid()));
  double seconds = 0, heap = 0, rss = 0;
  std::size_t series = 0;
  for (auto _ : state) {
    fs::remove_all(dir);
    prepareTimeSeriesFolder(dir.string());
    StudyOptions options;
    options.threads = 2;
    if (streamed)
      options.seriesSink = [&dir](const std::string& id, const ScenarioResult& run) {
        writeTimeSeriesFile(dir.string(), id, run);
      };
    malloc_trim(0);
    const double heapBefore = heapInUse();
    const long rssBefore = residentBytes();
    const auto start = std::chrono::steady_clock::now();
    StudyResult study = runStudyWith(standInStages(count), r.project, options, {}, nullptr);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    heap = heapInUse() - heapBefore;
    rss = static_cast<double>(residentBytes() - rssBefore);
    series = 0;
    for (const ArchitectureResult& a : study.architectures)
      for (const ScenarioResult& s : a.scenarios) series += !s.series.empty();
    benchmark::DoNotOptimize(study.architectures.data());
  }
  fs::remove_all(dir);
  state.counters["architectures"] = count;
  state.counters["s_per_arch"] = seconds / count;
  state.counters["heap_B_per_arch"] = heap / count;
  state.counters["rss_B_per_arch"] = rss / count;
  state.counters["series_held"] = static_cast<double>(series);
}

void BM_StudyPerArchitectureStreamed(benchmark::State& state) {
  runAtScale(state, true);
}
void BM_StudyPerArchitectureHeld(benchmark::State& state) {
  runAtScale(state, false);
}
BENCHMARK(BM_StudyPerArchitectureStreamed)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(BM_StudyPerArchitectureHeld)->Arg(100)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace tmsarch
