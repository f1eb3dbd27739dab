// libFuzzer target for the study directory reader (readStudyDirectory:
// run.json, results.json, project.json, features.json, architectures/ and
// timeseries/). An input is a whole directory packed as text: each file
// starts with a line "@@ <relative path>" and runs to the next such line
// (tests/fuzz/pack-study.sh packs a real one). The files are written to a
// scratch directory and read back; the reader must accept them or refuse
// them with an InputError naming the file, a message and a fix (and the
// place, unless the problem is the file as a whole).

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/study/StudyDirectoryReader.h"
#include "tests/fuzz/FuzzContract.h"

namespace {

namespace fs = std::filesystem;

// Paths stay inside the scratch directory: a name of safe characters, no
// "..", at most one folder level.
bool safePath(std::string_view p) {
  if (p.empty() || p.size() > 100 || p.front() == '/' || p.find("..") != std::string_view::npos) return false;
  int slashes = 0;
  for (char c : p) {
    if (c == '/') ++slashes;
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.' || c == '/' || c == '@';
    if (!ok) return false;
  }
  return slashes <= 1 && p.back() != '/';
}

const fs::path& scratch() {
  static const fs::path dir = fs::temp_directory_path() / ("fuzz-study-" + std::to_string(::getpid()));
  return dir;
}

void unpack(std::string_view text, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<std::size_t> heads;  // where each "@@ " line starts
  if (text.rfind("@@ ", 0) == 0) heads.push_back(0);
  for (std::size_t p = text.find("\n@@ "); p != std::string_view::npos; p = text.find("\n@@ ", p + 1))
    heads.push_back(p + 1);
  for (std::size_t i = 0; i < heads.size(); ++i) {
    const std::size_t eol = std::min(text.find('\n', heads[i]), text.size());
    const std::string_view name = text.substr(heads[i] + 3, eol - heads[i] - 3);
    const std::size_t begin = std::min(eol + 1, text.size());
    const std::size_t end = i + 1 < heads.size() ? heads[i + 1] : text.size();
    if (!safePath(name) || begin > end) continue;
    const fs::path file = dir / std::string(name);
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    std::ofstream(file, std::ios::binary).write(text.data() + begin, static_cast<std::streamsize>(end - begin));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tmsarch;
  constexpr const char* kTarget = "fuzz_study_directory";
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  unpack(text, scratch());
  try {
    const LoadedStudy loaded = readStudyDirectory(scratch().string(), StudyDirectoryOptions{});
    for (const ArchitectureResult& a : loaded.study.architectures)
      for (const ScenarioResult& s : a.scenarios)
        for (const auto& row : s.series.rows)
          if (row.size() != s.series.columns.size()) fuzz::fail(kTarget, "a time-series row of the wrong width", "");
  } catch (const InputError& e) {
    fuzz::checkLocated(kTarget, e, false);
  }
  return 0;
}
