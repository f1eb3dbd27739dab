#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/model/ClimatePresets.h"
#include "core/model/CycleNames.h"
#include "core/model/Diagnostic.h"
#include "core/model/ProjectFile.h"

namespace tmsarch::cli {
namespace {

// "-20,35" -> {-20, 35}; nothing on a malformed list (reported on err).
std::optional<std::vector<int>> parseClimates(const std::string& text, std::ostream& err) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size()) {
      err << "tmsarch-cli scenarios: --climate \"" << item
          << "\" is not a whole temperature (fix: give presets in degC separated by commas, e.g. -10,35)\n";
      return std::nullopt;
    }
    out.push_back(value);
  }
  if (out.empty()) {
    err << "tmsarch-cli scenarios: --climate needs at least one preset (-20, -10, 0, 35, 45)\n";
    return std::nullopt;
  }
  return out;
}

}  // namespace

int scenariosCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CommandLine cl("scenarios", "--climate T[,T...] [--cycle NAME] [--project P] [--out FILE [--replace]]",
                 "Generates the fixed-test suite of a market's climate from the project's modes "
                 "(docs/method.md#test-cases): presets -20, -10, 0, 35 and 45 degC. Each preset gives a fixed test "
                 "per driving mode whose ambient band holds it, a charging test per charging mode that applies, "
                 "and a dynamic test. Without --out, prints the scenarios as the \"scenarios\" array of a project "
                 "file; with --out, writes the project with them merged (a scenario of the same name is "
                 "replaced).");
  cl.option("--climate", "T[,T...]", "climate presets in degC: -20, -10, 0, 35, 45");
  cl.option("--cycle", "NAME", "drive cycle of the generated tests (default US06; a built-in name or a file path)");
  cl.option("--project", "P", "project whose modes the suite covers (default: the embedded default project)");
  cl.option("--out", "FILE", "write the project with the suite merged into FILE");
  cl.flag("--replace", "with --out: the suite replaces the project's scenarios instead of joining them");
  cl.epilog(
      "examples:\n  tmsarch-cli scenarios --climate -10\n"
      "  tmsarch-cli scenarios --climate -20,0,35 --cycle WLTC3b --out nordic.json --replace");
  int code = 0;
  if (!cl.parse(args, out, err, &code)) return code;
  if (!cl.has("--climate")) {
    err << "tmsarch-cli scenarios: give --climate (presets -20, -10, 0, 35, 45; see --help)\n";
    return kExitBadInput;
  }
  if (cl.has("--replace") && !cl.has("--out")) {
    err << "tmsarch-cli scenarios: --replace needs --out FILE\n";
    return kExitBadInput;
  }
  const auto climates = parseClimates(*cl.value("--climate"), err);
  if (!climates) return kExitBadInput;
  auto project = loadProjectOrDefault(cl.value("--project").value_or(""), err);
  if (!project) return kExitBadInput;
  const std::string cycle = cl.value("--cycle").value_or("US06");
  std::vector<Scenario> suite;
  try {
    for (int t : *climates) {
      auto part = climateSuite(*project, t, cycle);
      suite.insert(suite.end(), part.begin(), part.end());
    }
  } catch (const InputError& e) {
    printDiagnostics(e, err);
    return kExitBadInput;
  }
  Project merged = cl.has("--replace") ? *project : withScenarios(*project, suite);
  if (cl.has("--replace")) merged.scenarios = suite;
  // The suite must be a valid part of the project (a misspelt --cycle name,
  // a duplicate name): check before anything is printed or written.
  const auto problems = validateProject(merged, cl.value("--out").value_or("<generated suite>"));
  if (!problems.empty()) {
    for (const auto& d : problems) err << "error: " << d.format() << "\n";
    return kExitBadInput;
  }
  if (auto file = cl.value("--out")) {
    try {
      saveProject(merged, *file);
    } catch (const InputError& e) {
      printDiagnostics(e, err);
      return kExitBadInput;
    }
    err << *file << ": " << suite.size() << " generated scenarios, " << merged.scenarios.size() << " in all\n";
    return kExitOk;
  }
  Project only;
  only.scenarios = suite;
  const auto text = nlohmann::ordered_json::parse(serializeProject(only));
  out << text.at("scenarios").dump(2) << "\n";
  return kExitOk;
}

}  // namespace tmsarch::cli
