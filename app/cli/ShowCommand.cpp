#include <iomanip>
#include <ostream>
#include <sstream>

#include "CommandLine.h"
#include "Commands.h"
#include "model/ModeAnalysis.h"

namespace tmsarch::cli {
namespace {

std::string joinIds(const Project& p, const std::vector<int>& components) {
  std::string out;
  for (int c : components) out += (out.empty() ? "" : ",") + p.components[c].id;
  return out;
}

}  // namespace

int showCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CommandLine cl("show", "[PROJECT]",
                 "Prints one line per operating mode: its coolant groups with their driving pump, and its idle "
                 "components.");
  cl.positionals("PROJECT", "project file (JSON); the embedded default project when omitted");
  int code = 0;
  if (!cl.parse(args, out, err, &code)) return code;
  if (cl.positional().size() > 1) {
    err << "tmsarch-cli show: give one project file\n";
    return kExitBadInput;
  }
  auto project = loadProjectOrDefault(cl.positional().empty() ? "" : cl.positional()[0], err);
  if (!project) return kExitBadInput;

  out << std::left << std::setw(6) << "mode" << std::setw(56) << "groups {components} pump"
      << "idle\n";
  for (std::size_t m = 0; m < project->modes.size(); ++m) {
    ModeAnalysis a = analyzeMode(*project, static_cast<int>(m), nullptr);
    std::ostringstream groups;
    for (std::size_t g = 0; g < a.groups.size(); ++g) {
      if (g) groups << "  ";
      groups << "{" << joinIds(*project, a.groups[g].components) << "} "
             << project->components[a.groups[g].drivingPump].id;
    }
    out << std::setw(6) << project->modes[m].number << std::setw(56) << groups.str()
        << (a.idle.empty() ? "-" : joinIds(*project, a.idle)) << "\n";
  }
  return kExitOk;
}

}  // namespace tmsarch::cli
