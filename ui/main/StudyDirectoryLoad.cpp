#include "ui/main/StudyDirectoryLoad.h"

#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <utility>
#include <vector>

#include "core/model/Diagnostic.h"
#include "core/study/ParallelFor.h"
#include "core/study/ResultsFiles.h"

namespace tmsarch::ui {
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(Diagnostic{path.string(), "", "cannot read the time series",
                                "check that the file exists and that you may read it"});
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

LoadedStudy loadStudyDirectory(const std::string& dir, int threads, const TaskProgress& progress) {
  StudyDirectoryOptions options;
  options.threads = threads;
  options.timeSeries = false;  // read below, one step a file
  LoadedStudy loaded = readStudyDirectory(dir, options);

  const fs::path folder = fs::path(dir) / "timeseries";
  std::vector<std::pair<ScenarioResult*, fs::path>> files;
  for (ArchitectureResult& r : loaded.study.architectures)
    for (ScenarioResult& s : r.scenarios) files.emplace_back(&s, folder / timeSeriesFileName(r.arch.id, s.scenario));
  const auto total = static_cast<std::int64_t>(files.size()) + 1;
  if (progress) progress(1, total);
  // As readStudyDirectory: a study run with --timeseries none has no series
  // at all; a directory with some but not all is incomplete.
  bool any = false;
  for (const auto& [s, path] : files) any = any || fs::is_regular_file(path);
  if (!any) {
    if (progress) progress(total, total);
    return loaded;
  }
  for (const auto& [s, path] : files)
    if (s->ok && !fs::is_regular_file(path))
      throw InputError(Diagnostic{path.string(), "", "the time series of " + s->scenario + " is missing",
                                  "run the study again into this directory (tmsarch-cli study --out DIR)"});
  std::int64_t done = 1;
  std::mutex mutex;
  std::exception_ptr failure;
  parallelFor(
      files.size(), threads,
      [&](std::size_t i) {
        try {
          if (fs::is_regular_file(files[i].second))
            files[i].first->series = parseTimeSeriesCsv(readText(files[i].second), files[i].second.string());
        } catch (...) {
          std::lock_guard lock(mutex);
          if (!failure) failure = std::current_exception();
        }
        // Steps end on several workers: counted and reported under one lock,
        // so that the reports arrive in increasing order.
        std::lock_guard lock(mutex);
        if (progress) progress(++done, total);
      },
      nullptr);
  if (failure) std::rethrow_exception(failure);
  return loaded;
}

}  // namespace tmsarch::ui
