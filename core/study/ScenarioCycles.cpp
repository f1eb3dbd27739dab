#include "core/study/ScenarioCycles.h"

#include <filesystem>
#include <map>
#include <vector>

#include "core/model/CycleNames.h"
#include "core/model/Diagnostic.h"
#include "core/sim/StandardCycles.h"

namespace tmsarch {

std::string resolveScenarioCyclePath(const std::string& cycle, const std::string& projectDir) {
  if (cycle.empty()) return "default";
  if (auto name = canonicalCycleName(cycle)) return *name;
  std::filesystem::path p(cycle);
  if (p.is_relative() && !projectDir.empty()) p = std::filesystem::path(projectDir) / p;
  return p.string();
}

void checkScenarioCycles(const Project& project, const std::string& projectDir,
                         const std::optional<std::string>& override) {
  std::vector<Diagnostic> problems;
  std::map<std::string, bool> checked;  // one message per file, naming its first scenario
  for (const Scenario& s : project.scenarios) {
    const std::string path = resolveScenarioCyclePath(override ? *override : s.cycle, override ? "" : projectDir);
    if (path == "default" || !checked.emplace(path, true).second) continue;
    try {
      loadCycleSource(path);
    } catch (const InputError& e) {
      for (Diagnostic d : e.diagnostics()) {
        d.message =
            (override ? std::string("the --cycle file") : "scenario '" + s.name + "'") + " cannot run: " + d.message;
        problems.push_back(std::move(d));
      }
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
}

}  // namespace tmsarch
