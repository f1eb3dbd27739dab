#pragma once

#include <string_view>
#include <vector>

#include "core/sim/ScenarioResult.h"

namespace tmsarch {

// The plain numbers of a scenario run in results.json, each named once: the
// writer (ResultsFiles) and the reader (StudyDirectoryReader) both walk this
// list, so a key cannot be spelled two ways (docs/file-formats.md#results).
struct ScenarioResultNumber {
  std::string_view key;
  double ScenarioResult::*member;
  // Absent from results files of releases before the field was written: the
  // reader then leaves the default (0) rather than refusing the file.
  bool absentInOlderFiles = false;
};

const std::vector<ScenarioResultNumber>& scenarioResultNumbers();

}  // namespace tmsarch
