#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <ostream>

#include <nlohmann/json.hpp>

#include "CommandLine.h"
#include "Commands.h"
#include "enumerate/Enumerator.h"
#include "model/ArchitectureFile.h"
#include "model/AtomicFile.h"
#include "model/Diagnostic.h"
#include "valves/ValvePlacer.h"

namespace tmsarch::cli {

int enumerateCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CommandLine cl("enumerate", "--out DIR [options]",
                 "Enumerates reduced architectures that enable every mode of the project (SPEC 3) and writes "
                 "DIR/architectures/arch-NNN.json, DIR/discovery.csv (explored,unique) and DIR/summary.json.");
  cl.option("--project", "FILE", "project file (JSON); the embedded default project when omitted");
  cl.option("--sequences", "N", "random mode sequences to sample (default: the project's study settings)");
  cl.option("--seed", "S", "seed of the sampled sequences and tie choices");
  cl.option("--policy", "first|random|all",
            "how ties between minimum augmentations are decided; all branches on every tie (each sequence "
            "then is a search bounded by --max-states and --time-limit)");
  cl.flag("--exhaustive", "search every mode order (memoized) instead of sampling");
  cl.flag("--symmetry-memo",
          "exhaustive: memoize states up to port swaps (far fewer states; not exact in general, since ties "
          "are broken by port ids)");
  cl.option("--max-states", "K", "state budget of the exhaustive search");
  cl.option("--time-limit", "SEC", "time budget of the exhaustive search");
  cl.option("--threads", "T", "worker threads for sampling (0 = all cores); results do not depend on it");
  cl.option("--out", "DIR", "output directory (created if missing)");
  int code = 0;
  if (!cl.parse(args, out, err, &code)) return code;
  if (!cl.value("--out")) {
    err << "tmsarch-cli enumerate: --out DIR is required\n";
    return kExitBadInput;
  }
  const std::string projectPath = cl.value("--project").value_or("");
  auto project = loadProjectOrDefault(projectPath, err);
  if (!project) return kExitBadInput;

  EnumerationOptions o = enumerationOptions(project->study);
  o.projectFile = projectPath.empty() ? "<default project>" : projectPath;
  if (cl.has("--sequences")) {
    auto v = cl.integer("--sequences", 1, 100'000'000, err);
    if (!v) return kExitBadInput;
    o.sequences = static_cast<int>(*v);
  }
  if (cl.has("--seed")) {
    auto v = cl.integer("--seed", 0, std::numeric_limits<long long>::max(), err);
    if (!v) return kExitBadInput;
    o.seed = static_cast<std::uint64_t>(*v);
  }
  if (auto name = cl.value("--policy")) {
    auto policy = policyFromName(*name);
    if (!policy) {
      err << "tmsarch-cli enumerate: --policy must be first, random or all, not \"" << *name << "\"\n";
      return kExitBadInput;
    }
    o.policy = *policy;
  }
  if (cl.has("--exhaustive")) o.exhaustive = true;
  if (cl.has("--symmetry-memo")) o.symmetryMemo = true;
  if (cl.has("--max-states")) {
    auto v = cl.integer("--max-states", 1, std::numeric_limits<long long>::max(), err);
    if (!v) return kExitBadInput;
    o.maxStates = *v;
  }
  if (cl.has("--time-limit")) {
    auto v = cl.number("--time-limit", 0, 1e9, err);
    if (!v) return kExitBadInput;
    o.timeLimit_s = *v;
  }
  if (cl.has("--threads")) {
    auto v = cl.integer("--threads", 0, 1024, err);
    if (!v) return kExitBadInput;
    o.threads = static_cast<int>(*v);
  }

  const std::filesystem::path dir = *cl.value("--out");
  std::error_code ec;
  std::filesystem::create_directories(dir / "architectures", ec);
  if (ec) {
    err << "tmsarch-cli enumerate: cannot create " << (dir / "architectures").string() << ": " << ec.message() << "\n";
    return kExitBadInput;
  }

  std::mutex progressLock;
  auto lastReport = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  ProgressCallback progress = [&](const ProgressReport& r) {
    std::lock_guard<std::mutex> lock(progressLock);
    const auto now = std::chrono::steady_clock::now();
    if (now - lastReport < std::chrono::milliseconds(200) && r.done != r.total) return;
    lastReport = now;
    err << "enumerate: " << r.done;
    if (r.total > 0) err << "/" << r.total;
    err << (o.exhaustive ? " states, " : " sequences, ") << r.detail << "\n";
  };

  EnumerationResult result;
  try {
    result = enumerateArchitectures(*project, o, progress);
  } catch (const InputError& e) {
    err << formatDiagnostics(e.diagnostics());
    return kExitBadInput;
  }

  try {
    for (auto& arch : result.architectures) {
      placeValves(*project, arch);  // valves: minimum valve set, schedule and complexity (SPEC 4, 5)
      saveArchitecture(*project, arch, (dir / "architectures" / (arch.id + ".json")).string());
    }
    std::string csv = "explored,unique\n";
    for (const auto& p : result.discovery) csv += std::to_string(p.explored) + "," + std::to_string(p.unique) + "\n";
    writeFileAtomically((dir / "discovery.csv").string(), csv);
    nlohmann::json summary;
    summary["sequences"] = result.sequencesExplored;
    summary["states"] = result.statesExplored;
    summary["unique"] = result.architectures.size();
    summary["elapsed_s"] = result.elapsed_s;
    summary["completed"] = result.completed;
    summary["policy"] = o.exhaustive ? "exhaustive" : std::string(policyName(o.policy));
    summary["seed"] = o.seed;
    writeFileAtomically((dir / "summary.json").string(), summary.dump(2) + "\n");
  } catch (const std::exception& e) {
    err << "tmsarch-cli enumerate: " << e.what() << "\n";
    return kExitBadInput;
  }
  out << result.architectures.size() << " unique architectures from " << result.sequencesExplored
      << (o.exhaustive ? " complete sequences, " + std::to_string(result.statesExplored) + " states" : " sequences")
      << " in " << result.elapsed_s << " s" << (result.completed ? "" : " (stopped by a budget or cancel)") << "\n";
  return kExitOk;
}

}  // namespace tmsarch::cli
