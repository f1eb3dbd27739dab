#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/model/ModeAnalysis.h"

namespace tmsarch::cli {
namespace {

std::string joinIds(const Project& p, const std::vector<int>& components, const char* separator) {
  std::string out;
  for (int c : components) out += (out.empty() ? "" : separator) + p.components[c].id;
  return out;
}

struct Row {
  std::string mode, groups, pumps, idle;
};

void printRow(std::ostream& out, const Row& r, std::size_t modeWidth, std::size_t groupsWidth, std::size_t pumpsWidth) {
  out << r.mode << std::string(modeWidth - r.mode.size() + 2, ' ') << r.groups
      << std::string(groupsWidth - r.groups.size() + 2, ' ') << r.pumps
      << std::string(pumpsWidth - r.pumps.size() + 2, ' ') << r.idle << "\n";
}

}  // namespace

int showCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CommandLine cl("show", "[PROJECT]",
                 "Prints one line per operating mode: its coolant groups in processing order, the "
                 "driving pump of each group in the same order, and the idle components.");
  cl.positionals("PROJECT", "project file (JSON); the embedded default project when omitted");
  cl.epilog("example:\n  tmsarch-cli show            # the paper's 13 modes");
  int code = 0;
  if (!cl.parse(args, out, err, &code)) return code;
  if (cl.positional().size() > 1) {
    err << "tmsarch-cli show: give one project file (see tmsarch-cli show --help)\n";
    return kExitBadInput;
  }
  auto project = loadProjectOrDefault(cl.positional().empty() ? "" : cl.positional()[0], err);
  if (!project) return kExitBadInput;

  std::vector<Row> rows{{"mode", "groups", "driving pumps", "idle"}};
  for (std::size_t m = 0; m < project->modes.size(); ++m) {
    // The project loaded, so every group has a driving pump.
    ModeAnalysis a = analyzeMode(*project, static_cast<int>(m), nullptr);
    Row r{std::to_string(project->modes[m].number), "", "", a.idle.empty() ? "-" : joinIds(*project, a.idle, ",")};
    for (const auto& g : a.groups) {
      // Appending piece by piece: GCC 12 warns falsely (-Wrestrict) on "x" + std::string&&.
      if (!r.groups.empty()) r.groups += ' ';
      r.groups.append("{").append(joinIds(*project, g.components, ",")).append("}");
      if (!r.pumps.empty()) r.pumps += ' ';
      r.pumps.append(g.drivingPump >= 0 ? project->components[g.drivingPump].id : std::string("?"));
    }
    rows.push_back(std::move(r));
  }
  std::size_t modeWidth = 0, groupsWidth = 0, pumpsWidth = 0;
  for (const auto& r : rows) {
    modeWidth = std::max(modeWidth, r.mode.size());
    groupsWidth = std::max(groupsWidth, r.groups.size());
    pumpsWidth = std::max(pumpsWidth, r.pumps.size());
  }
  for (const auto& r : rows) printRow(out, r, modeWidth, groupsWidth, pumpsWidth);
  return kExitOk;
}

}  // namespace tmsarch::cli
