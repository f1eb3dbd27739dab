#include "core/hydraulics/FlowCheckedValves.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "core/hydraulics/HydraulicSolver.h"
#include "core/model/Units.h"
#include "core/plant/PlantBuilder.h"
#include "core/valves/ValvePlacer.h"
#include "core/valves/ValveProblem.h"

namespace tmsarch {
namespace {

std::string litresPerMinute(double q_Lpm) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g L/min", q_Lpm);
  return text;
}

std::string groupText(const Project& project, const std::vector<int>& components) {
  std::string out = "{";
  for (std::size_t k = 0; k < components.size(); ++k) out += (k ? "," : "") + project.components.at(components[k]).id;
  return out + "}";
}

std::vector<int> valveLines(const Architecture& arch) {
  std::vector<int> lines;
  for (std::size_t l = 0; l < arch.lines.size(); ++l)
    if (arch.lines[l].valve) lines.push_back(static_cast<int>(l));
  return lines;
}

// Lines that may still get a valve to help mode `mode`: unvalved and not
// preserved there (a preserved line stays open in the mode whatever happens).
std::vector<char> closableLines(const ValveProblem& problem, const Architecture& arch,
                                const std::vector<StarvedComponent>& starved) {
  std::vector<char> closable(arch.lines.size(), 0);
  for (const StarvedComponent& s : starved) {
    const auto mode = std::find_if(problem.modes.begin(), problem.modes.end(),
                                   [&](const ValveProblem::ModeTerminals& t) { return t.modeNumber == s.mode; });
    if (mode == problem.modes.end()) continue;
    for (std::size_t l = 0; l < arch.lines.size(); ++l)
      if (!arch.lines[l].valve && !mode->preserved[l]) closable[l] = 1;
  }
  return closable;
}

}  // namespace

std::vector<StarvedComponent> starvedComponents(const Project& project, const Architecture& arch,
                                                const FlowCheckOptions& options) {
  std::vector<StarvedComponent> starved;
  PlantNetwork plant;
  try {
    plant = buildPlant(project, arch);
  } catch (const std::exception&) {
    return starved;  // the verifier says why no plant can be built
  }
  for (std::size_t m = 0; m < plant.modes.size() && m < arch.modes.size(); ++m) {
    const HydraulicSolution solution = solveHydraulics(project, plant, static_cast<int>(m));
    if (!solution.converged) continue;
    const PlantMode& mode = plant.modes[m];
    for (std::size_t e = 0; e < plant.elements.size() && e < solution.flow_m3_per_s.size(); ++e) {
      const PlantElement& el = plant.elements[e];
      if (el.kind != ElementKind::Component || el.component < 0 ||
          el.component >= static_cast<int>(mode.groupOfComponent.size()))
        continue;
      const int group = mode.groupOfComponent[el.component];
      const double q_Lpm = toLitresPerMinute(solution.flow_m3_per_s[e]);
      if (group < 0 || std::abs(q_Lpm) >= options.minGroupFlow_Lpm) continue;
      StarvedComponent s;
      s.mode = mode.mode;
      s.component = el.component;
      s.flow_Lpm = q_Lpm;
      s.reason = "mode " + std::to_string(mode.mode) + ": " + project.components.at(el.component).id + " of group " +
                 groupText(project, arch.modes[m].groups.at(group).components) + " carries no flow (" +
                 litresPerMinute(q_Lpm) + ")";
      starved.push_back(std::move(s));
    }
  }
  return starved;
}

void placeValvesWithFlowCheck(const Project& project, Architecture& arch, const FlowCheckOptions& options) {
  placeValves(project, arch);
  std::vector<StarvedComponent> starved = starvedComponents(project, arch, options);
  if (starved.empty()) return;  // the minimum stands

  const ValveProblem problem = makeValveProblem(project, arch);
  {
    // With every line valved, each mode keeps only its preserved lines open:
    // the most any valve set can close. A mode's flows depend only on its
    // open lines, so if a component starves even then, nothing helps; if
    // not, the loop below ends at the latest when it has valved every line
    // a starving mode does not preserve.
    std::vector<int> every(arch.lines.size());
    for (std::size_t l = 0; l < every.size(); ++l) every[l] = static_cast<int>(l);
    Architecture closed = arch;
    applyValveSet(project, problem, every, closed);
    const std::vector<StarvedComponent> still = starvedComponents(project, closed, options);
    if (!still.empty()) {
      std::string reason = still.front().reason + " even with every closable line closed";
      if (still.size() > 1) reason += " (and " + std::to_string(still.size() - 1) + " more starved components)";
      throw FlowStarvationError(reason);
    }
  }
  std::vector<int> valves = valveLines(arch);
  std::vector<int> added;
  // Adding a valve keeps isolation and flow restriction (docs/method.md#valve-placement:
  // feasibility is monotone), so only the flows need checking.
  while (!starved.empty()) {
    const std::vector<char> closable = closableLines(problem, arch, starved);
    int bestLine = -1;
    std::vector<StarvedComponent> bestStarved;
    for (std::size_t l = 0; l < closable.size(); ++l) {
      if (!closable[l]) continue;
      std::vector<int> trial = valves;
      trial.insert(std::upper_bound(trial.begin(), trial.end(), static_cast<int>(l)), static_cast<int>(l));
      Architecture candidate = arch;
      applyValveSet(project, problem, trial, candidate);
      std::vector<StarvedComponent> left = starvedComponents(project, candidate, options);
      if (bestLine < 0 || left.size() < bestStarved.size()) {
        bestLine = static_cast<int>(l);
        bestStarved = std::move(left);
      }
    }
    if (bestLine < 0)  // cannot happen after the check above; kept so that the loop surely ends
      throw FlowStarvationError(starved.front().reason + " with every closable line closed");
    valves.insert(std::upper_bound(valves.begin(), valves.end(), bestLine), bestLine);
    added.push_back(bestLine);
    applyValveSet(project, problem, valves, arch);
    starved = std::move(bestStarved);
  }
  // A valve that helped only together with a later one may be redundant now.
  for (auto it = added.rbegin(); it != added.rend(); ++it) {
    std::vector<int> fewer = valves;
    fewer.erase(std::find(fewer.begin(), fewer.end(), *it));
    Architecture candidate = arch;
    applyValveSet(project, problem, fewer, candidate);
    if (!starvedComponents(project, candidate, options).empty()) continue;
    valves = std::move(fewer);
    arch = std::move(candidate);
  }
}

}  // namespace tmsarch
