#pragma once

#include <atomic>
#include <chrono>
#include <set>
#include <string>
#include <thread>

#include "core/model/CycleNames.h"
#include "core/model/Diagnostic.h"
#include "core/model/ProjectFile.h"
#include "core/study/StudyStages.h"

namespace tmsarch::testing {

// Stages with known, deterministic outputs: architecture k has complexity
// factor k, verification fails for the ids in `unverified`, and a scenario's
// energy and time to comfort are simple functions of (k, scenario index), so
// the pipeline's assembly can be checked value by value.
struct FakeStageConfig {
  int architectures = 5;
  std::set<std::string> unverified;
  std::set<std::pair<std::string, std::string>> throwing;  // (arch id, scenario) whose simulation throws
  std::chrono::milliseconds simulationTime{0};             // polls cancel every 1 ms meanwhile
  std::atomic<int>* simulations = nullptr;                 // counts simulate calls
};

inline std::string fakeId(int k) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "arch-%03d", k);
  return buffer;
}

inline int fakeIndex(const std::string& id) {
  return std::stoi(id.substr(5));
}

inline StudyStages fakeStages(const FakeStageConfig& config) {
  StudyStages s;
  s.enumerate = [config](const Project& p, const EnumerationOptions& o, const ProgressCallback& progress,
                         const CancelFlag*) {
    EnumerationResult r;
    for (int k = 1; k <= config.architectures; ++k) {
      Architecture a;
      a.id = fakeId(k);
      a.origin.seed = o.seed;
      a.origin.policy = "random";
      for (const Mode& m : p.modes) a.modes.push_back({m.number, {}, {}});
      r.architectures.push_back(a);
      r.discovery.push_back({k * 10, k});
      if (progress) progress({"enumerate", k, config.architectures, ""});
    }
    r.sequencesExplored = o.sequences;
    return r;
  };
  s.placeValves = [](const Project&, Architecture& a) {
    const int k = fakeIndex(a.id);
    a.complexity.valves = k;
    a.complexity.tJunctions = 1;
    a.complexity.crossJunctions = 0;
    a.complexity.factor = a.complexity.valves + a.complexity.tJunctions + a.complexity.crossJunctions;
  };
  s.verify = [config](const Project&, const Architecture& a) {
    VerificationReport r;
    if (config.unverified.count(a.id)) r.issues.push_back({3, "CAB (idle) lies on a loop with group {LCC,BAT}"});
    return r;
  };
  s.buildPlant = [](const Project&, const Architecture&) {
    PlantNetwork plant;
    PlantElement line;
    line.kind = ElementKind::Line;
    line.label = "L0";
    PlantElement cabin;
    cabin.kind = ElementKind::Component;
    cabin.label = "CAB";
    plant.elements = {line, cabin};
    return plant;
  };
  s.simulate = [config](const Project& p, const Architecture& a, const PlantNetwork&, const Scenario& sc,
                        const DriveCycle&, const CancelFlag* cancel) {
    if (config.simulations) ++*config.simulations;
    if (config.throwing.count({a.id, sc.name})) throw std::runtime_error("CVODE failed: too much work");
    ScenarioResult r;
    r.scenario = sc.name;
    r.kind = sc.kind;
    r.mode = sc.mode;
    auto until = std::chrono::steady_clock::now() + config.simulationTime;
    while (std::chrono::steady_clock::now() < until) {
      if (cancelled(cancel)) {
        r.error = "cancelled";
        return r;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const int k = fakeIndex(a.id);
    const auto index = static_cast<double>(p.findScenario(sc.name) - p.scenarios.data());
    r.ok = true;
    r.energy_kWh = 1.0 + 0.1 * k + 0.01 * index;
    r.deltaT_cabin_K = 10.0 - k;
    r.batteryRise_K = 0.5 * k;
    if (k % 2 == 1) r.tHeat_s = 100.0 * k;  // even architectures never reach comfort
    r.modesVisited = {sc.kind == Scenario::Kind::Fixed ? sc.mode : 1};
    r.series.columns = {{Signal::Time, "", "time_s"},
                        {Signal::CabinAir, "", "T_cabin_C"},
                        {Signal::LumpTemperature, "L0", "T_L0_C"},
                        {Signal::LumpTemperature, "CAB", "T_CAB_C"},
                        {Signal::ElementFlow, "CAB", "q_CAB_Lpm"}};
    r.series.rows = {{0, sc.cabin0_C, 1, 2, 3}, {1, sc.cabin0_C + 0.1 * k, 4, 5, 6}};
    return r;
  };
  // The stand-in and the built-in schedules load (a two-sample standstill
  // here); any file path fails as a missing file would.
  s.loadCycle = [](const std::string& path) {
    if (path != "default" && !canonicalCycleName(path))
      throw InputError(Diagnostic{path, "", "cannot open the file", "give the path of a readable drive-cycle file"});
    DriveCycle c;
    c.name = "default";
    c.time_s = {0, 1};
    c.speed_mps = {0, 0};
    return c;
  };
  return s;
}

}  // namespace tmsarch::testing
