#pragma once

#include <optional>
#include <string>

#include "core/model/Project.h"

namespace tmsarch {

// Where a scenario's cycle comes from: a built-in name in its canonical
// spelling ("default" for the stand-in, "US06", ...; any case matches) or a
// file path, a relative one taken from the project's folder
// (docs/method.md#test-cases). loadCycleSource reads the result.
std::string resolveScenarioCyclePath(const std::string& cycle, const std::string& projectDir);

// Loads every cycle the scenarios would run (or `override` for all of them)
// before any work starts, so a missing, malformed or implausible cycle stops
// the command at once instead of failing each simulation
// (docs/method.md#faults). Throws InputError with one diagnostic per bad
// cycle, each naming the scenario, the file and the line.
void checkScenarioCycles(const Project& project, const std::string& projectDir,
                         const std::optional<std::string>& override = std::nullopt);

}  // namespace tmsarch
