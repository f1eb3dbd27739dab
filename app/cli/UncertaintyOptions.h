#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>

#include "app/cli/CommandLine.h"

namespace tmsarch::cli {

// --uncertainty N and --uncertainty-seed S of the study command: the robust
// front's sample count and seed (docs/method.md#robust-front), with the
// limits of the project file's uncertainty section (model/ProjectSchema.h).
struct UncertaintyOverrides {
  std::optional<int> samples;
  std::optional<std::uint64_t> seed;
};

void declareUncertaintyOptions(CommandLine& cl);

// False after printing the reason on err when a value is malformed or out of
// range; options not given stay unset.
bool readUncertaintyOptions(const CommandLine& cl, std::ostream& err, UncertaintyOverrides* overrides);

}  // namespace tmsarch::cli
