#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <future>
#include <limits>
#include <mutex>
#include <ostream>

#include "CommandLine.h"
#include "Commands.h"
#include "model/AtomicFile.h"
#include "model/Diagnostic.h"
#include "study/ArchitectureDrawing.h"
#include "study/HtmlReport.h"
#include "study/ResultsFiles.h"
#include "study/Study.h"
#include "study/StudyReport.h"
#include "study/TextJoin.h"

#ifdef TMSARCH_HAVE_REPORT_PDF
#include "report/GuiApplication.h"
#include "report/PdfReport.h"
#endif

namespace tmsarch::cli {
namespace {

// Ctrl-C cancels the study; nothing is written then (SPEC 11).
CancelFlag interrupted{false};
extern "C" void onInterrupt(int) {
  interrupted.store(true);
}

// Prints a line per stage start and then every tenth of the way, so a long
// study shows life without flooding the terminal.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(std::ostream& err) : err_(err) {}
  void operator()(const ProgressReport& r) {
    std::lock_guard lock(mutex_);
    const int decile = r.total > 0 ? static_cast<int>(10 * r.done / r.total) : -1;
    if (r.stage == stage_ && decile == decile_) return;
    if (r.stage != stage_) decile_ = -2;
    if (r.stage == stage_ && decile <= decile_) return;
    stage_ = r.stage;
    decile_ = decile;
    err_ << "[" << r.stage << "] " << r.done;
    if (r.total > 0) err_ << "/" << r.total;
    if (!r.detail.empty()) err_ << "  " << r.detail;
    err_ << "\n" << std::flush;
  }

 private:
  std::ostream& err_;
  std::mutex mutex_;
  std::string stage_;
  int decile_ = -2;
};

std::string utcNow() {
  std::time_t now = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return buffer;
}

}  // namespace

int studyCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CommandLine cl("study",
                 "--out DIR [--project P] [--cycle FILE] [--sequences N] [--seed S] [--threads T] "
                 "[--timeseries LEVEL] [--no-pdf]",
                 "Runs the whole study: enumerate, place valves, verify, simulate every verified architecture in "
                 "every scenario, performance objective (Eq. 9) and Pareto front. Writes DIR/architectures/*.json, "
                 "DIR/results.json, DIR/results.csv, DIR/timeseries/, DIR/report.html and DIR/report.pdf. Exit 0 "
                 "when everything ran, 1 when an architecture failed verification or a simulation failed (the "
                 "reasons are in the results and the report), 2 on bad input. Ctrl-C cancels and writes nothing.");
  cl.option("--project", "P", "project file (JSON); the embedded default project when omitted");
  cl.option("--cycle", "FILE", "drive cycle for every scenario (CSV or EPA text), replacing each scenario's own");
  cl.option("--sequences", "N", "random mode sequences to sample (the project's study settings otherwise)");
  cl.option("--seed", "S", "seed of the sampled sequences");
  cl.option("--threads", "T", "worker threads (default: the project's setting, else every core)");
  cl.option("--out", "DIR", "output directory (created when missing)");
  cl.option("--timeseries", "LEVEL",
            "summary (default: vehicle-level columns and component temperatures), full (every element and flow) "
            "or none");
  cl.flag("--no-pdf", "write the HTML report only");
  int code = 0;
  if (!cl.parse(args, out, err, &code)) return code;
  if (!cl.value("--out")) {
    err << "tmsarch-cli study: --out DIR is required\n";
    return kExitBadInput;
  }
  const std::string projectPath = cl.value("--project").value_or("");
  auto project = loadProjectOrDefault(projectPath, err);
  if (!project) return kExitBadInput;

  StudyOptions options;
  if (!projectPath.empty()) options.projectDir = std::filesystem::path(projectPath).parent_path().string();
  if (auto cycle = cl.value("--cycle")) {
    if (!std::filesystem::is_regular_file(*cycle)) {
      err << "error: " << *cycle << ": the drive cycle file does not exist (fix: give the path of a CSV or EPA "
          << "schedule file)\n";
      return kExitBadInput;
    }
    options.cyclePath = std::filesystem::absolute(*cycle).string();
  }
  if (cl.has("--sequences")) {
    auto n = cl.integer("--sequences", 1, 10'000'000, err);
    if (!n) return kExitBadInput;
    options.sequences = static_cast<int>(*n);
  }
  if (cl.has("--seed")) {
    auto s = cl.integer("--seed", 0, std::numeric_limits<long long>::max(), err);
    if (!s) return kExitBadInput;
    options.seed = static_cast<std::uint64_t>(*s);
  }
  if (cl.has("--threads")) {
    auto t = cl.integer("--threads", 1, 1024, err);
    if (!t) return kExitBadInput;
    options.threads = static_cast<int>(*t);
  }
  if (auto detail = cl.value("--timeseries")) {
    if (*detail == "summary") {
      options.timeSeries = TimeSeriesDetail::Summary;
    } else if (*detail == "full") {
      options.timeSeries = TimeSeriesDetail::Full;
    } else if (*detail == "none") {
      options.timeSeries = TimeSeriesDetail::None;
    } else {
      err << "tmsarch-cli study: --timeseries takes summary, full or none, not \"" << *detail << "\"\n";
      return kExitBadInput;
    }
  }
  const std::string dir = *cl.value("--out");
  const bool pdf = !cl.has("--no-pdf");

  ProgressPrinter printer(err);
  StudyCallbacks callbacks;
  callbacks.progress = [&printer](const ProgressReport& r) { printer(r); };
  interrupted = false;
  auto previous = std::signal(SIGINT, onInterrupt);
  const auto start = std::chrono::steady_clock::now();
  StudyResult study;
  try {
    study = runStudy(*project, options, callbacks, &interrupted);
  } catch (const InputError& e) {
    std::signal(SIGINT, previous);
    for (const auto& d : e.diagnostics()) err << "error: " << d.format() << "\n";
    return kExitBadInput;
  }
  std::signal(SIGINT, previous);
  if (study.cancelled) {
    err << "tmsarch-cli study: cancelled; nothing was written\n";
    return kExitFailure;
  }

  try {
    printer({"report", 0, 3, ""});
    // The result files (mostly time series) and the reports are
    // independent: write the files on other threads meanwhile.
    auto files = std::async(std::launch::async, [&] { writeStudyFiles(*project, study, dir, study.threads); });
    StudyReportOptions reportOptions;
    reportOptions.drawArchitecture = reportArchitectureDrawing;
    reportOptions.generatedAt = "Generated " + utcNow() + " by tmsarch-cli study";
    ReportDocument doc = buildStudyReport(*project, study, reportOptions);
    const auto root = std::filesystem::path(dir);
    std::error_code ec;
    std::filesystem::create_directories(root, ec);
    writeFileAtomically((root / "report.html").string(), renderHtmlReport(doc));
    printer({"report", 1, 3, "report.html"});
    if (pdf) {
#ifdef TMSARCH_HAVE_REPORT_PDF
      ensureGuiApplication();
      PdfReportInfo info = renderPdfReport(doc, (root / "report.pdf").string());
      printer({"report", 2, 3, "report.pdf, " + std::to_string(info.pages) + " pages"});
#else
      err << "note: this build has no Qt; report.pdf was not written (use the HTML report)\n";
#endif
    }
    files.get();
    printer({"report", 3, 3, "results and time series"});
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics()) err << "error: " << d.format() << "\n";
    return kExitBadInput;
  }

  int verified = 0, failedRuns = 0, runs = 0;
  std::string front;
  for (const ArchitectureResult& r : study.architectures) {
    verified += r.verified;
    for (const ScenarioResult& s : r.scenarios) runs++, failedRuns += !s.ok;
    if (r.pareto) appendItem(front, " ", r.arch.id);
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out << study.architectures.size() << " unique architectures, " << verified << " verified, " << runs - failedRuns
      << "/" << runs << " simulations ok; Pareto front: " << (front.empty() ? "-" : front) << "\n"
      << "wrote " << dir << " in " << elapsed << " s (" << study.threads << " threads)\n";
  const bool allOk = verified == static_cast<int>(study.architectures.size()) && failedRuns == 0;
  return allOk ? kExitOk : kExitFailure;
}

}  // namespace tmsarch::cli
