#include <ostream>

#include "CommandLine.h"
#include "Commands.h"

namespace tmsarch::cli {

int validateCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CommandLine cl("validate", "[PROJECT]",
                 "Checks a project file (the embedded default project when PROJECT is omitted). Exit 0 when it is "
                 "valid, 2 with every problem, located, on stderr.");
  cl.positionals("PROJECT", "project file (JSON)");
  int code = 0;
  if (!cl.parse(args, out, err, &code)) return code;
  if (cl.positional().size() > 1) {
    err << "tmsarch-cli validate: give one project file\n";
    return kExitBadInput;
  }
  const std::string path = cl.positional().empty() ? "" : cl.positional()[0];
  auto project = loadProjectOrDefault(path, err);
  if (!project) return kExitBadInput;
  out << (path.empty() ? "<default project>" : path) << ": valid (" << project->components.size() << " components, "
      << project->modes.size() << " modes, " << project->scenarios.size() << " scenarios)\n";
  return kExitOk;
}

}  // namespace tmsarch::cli
