#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/sim/ScenarioResult.h"

namespace tmsarch {

// Every scenario result of one architecture as bytes and back, exactly (the
// doubles bit for bit, the time series included). Results that travel between
// processes (MPI ranks) or wait on disk for a resumed run
// (docs/method.md#files) must come back identical, so that results.json does
// not depend on where or when a simulation ran. Native byte order: the
// bytes are read by the same build on the same kind of machine.
std::string encodeArchitectureRuns(const std::string& archId, const std::vector<ScenarioResult>& runs);

struct DecodedArchitectureRuns {
  std::string archId;
  std::vector<ScenarioResult> runs;
};
// Throws std::runtime_error for bytes that are cut short or malformed.
DecodedArchitectureRuns decodeArchitectureRuns(std::string_view bytes);

}  // namespace tmsarch
