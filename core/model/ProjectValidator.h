#pragma once

#include <set>
#include <string>
#include <vector>

#include "core/model/Diagnostic.h"
#include "core/model/Project.h"

namespace tmsarch {

// The meaning of a project (docs/method.md#faults): physical ranges, unique ids and names,
// references, modes that are empty, contradictory or have no driving pump.
// Runs on in-memory projects (the GUI while the user edits) and after a file
// is read. `readProblems` are the problems the file reader already reported:
// a check whose subject the reader already found broken stays silent, so a
// user sees the cause once and not its consequences.
class ProjectValidator {
 public:
  ProjectValidator(const Project& project, std::string file, const std::vector<Diagnostic>* readProblems = nullptr);

  std::vector<Diagnostic> run();

 private:
  bool trusted(const std::string& pointer) const;
  void report(const std::string& pointer, std::string message, std::string fix);
  // `why`, when given, follows the range in the fix.
  void checkRange(const std::string& pointer, const char* key, double value, double min, double max,
                  const char* why = nullptr);
  // A whole-number setting at pointer/key outside [min, max] is reported as
  // out of range with `fix`.
  void checkCount(const std::string& pointer, const char* key, long long value, long long min, long long max,
                  const std::string& fix);

  void checkComponents();
  void checkComponent(std::size_t index);
  void checkComponentResistances();
  void checkPumpPriority();
  void checkModes();
  void checkModeEdges(std::size_t index);
  void checkConditions(std::size_t index);
  void checkActionsAgainstEdges(std::size_t index);
  void checkModePairs();
  void checkScenarios();
  void checkParameters();
  void checkStudy();
  void checkUncertainty();
  void checkTuning();
  void checkBrushes();
  void checkObjective();

  bool edgesUsable(std::size_t modeIndex) const;  // every edge joins two different known components

  const Project& project_;
  std::string file_;
  std::set<std::string> readPointers_;  // where the reader found problems
  std::vector<Diagnostic> out_;
};

}  // namespace tmsarch
