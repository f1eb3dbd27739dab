#include <ostream>

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/ReasonTally.h"
#include "core/model/ArchitectureFile.h"
#include "core/model/Diagnostic.h"
#include "core/verify/Verifier.h"

namespace tmsarch::cli {

int verifyCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CommandLine cl("verify", "[--project P] FILE...",
                 "Checks architecture files (tmsarch-architecture/1) against every mode of the project with the "
                 "independent verifier: structure, loops, isolation, flow restriction and the hydraulic "
                 "solution. Prints one line per problem (architecture, mode, reason). Exit 0 when every file "
                 "passes, 1 when one fails, 2 when a file cannot be read.");
  cl.option("--project", "FILE", "project file (JSON); the embedded default project when omitted");
  cl.flag("--no-hydraulics", "skip the hydraulic flow check");
  cl.positionals("FILE", "architecture files (JSON)");
  int code = 0;
  if (!cl.parse(args, out, err, &code)) return code;
  if (cl.positional().empty()) {
    err << "tmsarch-cli verify: give at least one architecture file\n";
    return kExitBadInput;
  }
  auto project = loadProjectOrDefault(cl.value("--project").value_or(""), err);
  if (!project) return kExitBadInput;
  VerificationOptions options;
  options.hydraulics = !cl.has("--no-hydraulics");

  bool badInput = false, failed = false;
  int passed = 0;
  ReasonTally reasons;  // the same problem in many files is one line on the terminal
  for (const std::string& file : cl.positional()) {
    Architecture arch;
    try {
      arch = loadArchitecture(*project, file);
    } catch (const InputError& e) {
      printDiagnostics(e, err);
      badInput = true;
      continue;
    }
    const std::string name = arch.id.empty() ? file : arch.id;
    const VerificationReport report = verifyArchitectureWith(*project, arch, options);
    if (report.ok()) {
      ++passed;
      continue;
    }
    failed = true;
    for (const VerificationIssue& issue : report.issues) {
      const std::string where = issue.mode ? "mode " + std::to_string(issue.mode) : std::string("structure");
      out << name << ": " << where << ": " << issue.reason << "\n";
      reasons.add(where + ": " + issue.reason, name);
    }
  }
  reasons.print(err, "verification failures, by reason");
  err << "verified " << cl.positional().size() << " file(s): " << passed << " passed\n";
  if (badInput) return kExitBadInput;
  return failed ? kExitFailure : kExitOk;
}

}  // namespace tmsarch::cli
