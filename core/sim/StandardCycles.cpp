#include "core/sim/StandardCycles.h"

#include <optional>

#include "core/model/CycleNames.h"
#include "core/model/Diagnostic.h"
#include "core/sim/Sha256.h"

namespace tmsarch {

namespace embedded {
std::string_view cycleUddsCsv();
std::string_view cycleHwfetCsv();
std::string_view cycleUs06Csv();
std::string_view cycleWltc3bCsv();
}  // namespace embedded

const std::vector<StandardCycle>& standardCycles() {
  // The digests are those of resources/cycles/README.md; a test holds the
  // two lists equal.
  static const std::vector<StandardCycle> cycles{
      {"UDDS", "EPA Urban Dynamometer Driving Schedule", "resources/cycles/UDDS.csv",
       "0b61a56702b53e8944d82f1dc903a69f21b2d4d133fb4e70c93c043abeed53d6", embedded::cycleUddsCsv},
      {"HWFET", "EPA Highway Fuel Economy Test Driving Schedule", "resources/cycles/HWFET.csv",
       "e5f2564716b948f5d27bd8f9d89afce0c2591f2df5f444ee7757857ca29264d0", embedded::cycleHwfetCsv},
      {"US06", "EPA US06 Supplemental FTP Driving Schedule", "resources/cycles/US06.csv",
       "a3b733440d6376a813a7655c494bb0d58824b6a5bc153c803d7220d3b0baa78c", embedded::cycleUs06Csv},
      {"WLTC3b", "WLTC class 3b (UN GTR No. 15, Annex 1)", "resources/cycles/WLTC3b.csv",
       "d6f960e2fded87cfc272b756c462d78f531b82bb9e4dd6c87530429a64dcb2f2", embedded::cycleWltc3bCsv},
  };
  return cycles;
}

const StandardCycle* findStandardCycle(std::string_view name) {
  const std::optional<std::string> canonical = canonicalCycleName(name);
  if (!canonical) return nullptr;
  for (const StandardCycle& c : standardCycles())
    if (*canonical == c.name) return &c;
  return nullptr;
}

DriveCycle parseStandardCycle(const StandardCycle& cycle, std::string_view bytes) {
  const std::string label = std::string("built-in cycle ") + cycle.name + " (" + cycle.resource + ")";
  const std::string digest = sha256Hex(bytes);
  if (digest != cycle.sha256)
    throw InputError(
        Diagnostic{label, "SHA-256",
                   "the embedded data is corrupt: its SHA-256 is " + digest + ", the shipped file's is " + cycle.sha256,
                   "rebuild tmsarch from an intact source tree (resources/cycles/README.md lists the "
                   "digests), or give the schedule as a file path"});
  DriveCycle c = parseDriveCycle(std::string(bytes), label);
  c.name = cycle.name;
  return c;
}

const DriveCycle& standardDriveCycle(std::string_view name) {
  // Parsed once; a failure is kept and thrown again on every request.
  struct Loaded {
    std::optional<DriveCycle> cycle;
    std::vector<Diagnostic> problems;
  };
  static const std::vector<Loaded> loaded = [] {
    std::vector<Loaded> out;
    for (const StandardCycle& c : standardCycles()) {
      Loaded l;
      try {
        l.cycle = parseStandardCycle(c, c.bytes());
      } catch (const InputError& e) {
        l.problems = e.diagnostics();
      }
      out.push_back(std::move(l));
    }
    return out;
  }();
  const auto& all = standardCycles();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (findStandardCycle(name) != &all[i]) continue;
    if (!loaded[i].cycle) throw InputError(loaded[i].problems);
    return *loaded[i].cycle;
  }
  throw InputError(Diagnostic{"drive cycle", "\"" + std::string(name) + "\"", "no built-in drive cycle has this name",
                              unknownCycleNameFix(name)});
}

DriveCycle loadCycleSource(const std::string& source) {
  if (canonicalCycleName(source) == "default") return defaultDriveCycle();
  if (findStandardCycle(source)) return standardDriveCycle(source);
  return loadDriveCycle(source);
}

}  // namespace tmsarch
