// The whole default study (docs/method.md): 150 sampled sequences, valves,
// verification, every unique architecture in all 13 scenarios, Pareto, the
// result files and the HTML report (and the PDF where the Qt report library
// is built). Target: under 20 s wall on 2 cores.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/model/AtomicFile.h"
#include "core/model/ProjectFile.h"
#include "core/report/ArchitectureDrawing.h"
#include "core/report/HtmlReport.h"
#include "core/report/StudyReport.h"
#include "core/study/ResultsFiles.h"
#include "core/study/Study.h"

#ifdef TMSARCH_BENCH_PDF
#include "ui/pdf/GuiApplication.h"
#include "ui/pdf/PdfReport.h"
#endif

namespace {

void BM_DefaultStudy(benchmark::State& state) {
  using namespace tmsarch;
  const Project& project = defaultProject();
  const auto dir = std::filesystem::temp_directory_path() / "tmsarch-study-bench";
#ifdef TMSARCH_BENCH_PDF
  ensureGuiApplication();
#endif
  std::size_t architectures = 0, runs = 0;
  for (auto _ : state) {
    StudyOptions options;
    options.threads = static_cast<int>(state.range(0));
    StudyResult study = runStudy(project, options);
    writeStudyFiles(project, study, dir.string(), study.threads);
    StudyReportOptions reportOptions;
    reportOptions.drawArchitecture = reportArchitectureDrawing;
    ReportDocument doc = buildStudyReport(project, study, reportOptions);
    writeFileAtomically((dir / "report.html").string(), renderHtmlReport(doc));
#ifdef TMSARCH_BENCH_PDF
    renderPdfReport(doc, (dir / "report.pdf").string());
#endif
    architectures = study.architectures.size();
    runs = 0;
    for (const auto& a : study.architectures) runs += a.scenarios.size();
  }
  state.counters["architectures"] = static_cast<double>(architectures);
  state.counters["simulations"] = static_cast<double>(runs);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_DefaultStudy)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
