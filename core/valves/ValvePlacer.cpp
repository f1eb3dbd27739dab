#include "core/valves/ValvePlacer.h"

#include "core/model/Diagnostic.h"
#include "core/valves/ArchitectureComplexity.h"
#include "core/valves/ValveProblem.h"
#include "core/valves/ValveSearch.h"

namespace tmsarch {

void placeValves(const Project& project, Architecture& arch) {
  const ValveProblem problem = makeValveProblem(project, arch);
  const ValveSearchResult result = findMinimumValves(project, problem);
  if (!result.feasible) {
    std::vector<Diagnostic> problems;
    for (const auto& v : result.unavoidable)
      problems.push_back(Diagnostic{"<architecture " + arch.id + ">", "/modes/" + std::to_string(v.mode),
                                    "mode " + std::to_string(problem.modes[v.mode].modeNumber) + ": " + v.reason +
                                        " through its preserved lines alone",
                                    "no valve set can fix this; re-route the mode's groups"});
    throw InputError(std::move(problems));
  }
  applyValveSet(project, problem, result.valves, arch);
}

void applyValveSet(const Project& project, const ValveProblem& problem, const std::vector<int>& valveLines,
                   Architecture& arch) {
  for (auto& line : arch.lines) line.valve = false;
  for (int l : valveLines) arch.lines[l].valve = true;
  for (std::size_t m = 0; m < arch.modes.size(); ++m) {
    auto& closed = arch.modes[m].closedValves;
    closed.clear();
    for (std::size_t l = 0; l < arch.lines.size(); ++l)
      if (arch.lines[l].valve && !problem.modes[m].preserved[l]) closed.push_back(static_cast<int>(l));
  }
  arch.complexity = architectureComplexity(project, arch);
}

}  // namespace tmsarch
