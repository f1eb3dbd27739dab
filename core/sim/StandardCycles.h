#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/sim/DriveCycle.h"

namespace tmsarch {

// An official drive schedule shipped in resources/cycles and embedded in the
// program (docs/method.md#test-cases). Its provenance is in
// resources/cycles/README.md.
struct StandardCycle {
  const char* name;      // the name a scenario selects it by: "US06"
  const char* title;     // "EPA US06 Supplemental FTP Driving Schedule"
  const char* resource;  // "resources/cycles/US06.csv"
  const char* sha256;    // of the shipped file, as the README lists it
  std::string_view (*bytes)();
};

// UDDS, HWFET, US06 and WLTC3b, in that order.
const std::vector<StandardCycle>& standardCycles();
// The schedule called `name` (any case), or nullptr.
const StandardCycle* findStandardCycle(std::string_view name);

// Parses `bytes` as `cycle` after checking their SHA-256: a digest that
// differs means the embedded data is corrupt, an InputError naming the
// schedule, both digests and the fix.
DriveCycle parseStandardCycle(const StandardCycle& cycle, std::string_view bytes);

// The schedule called `name` (any case), parsed and checked once per
// process; throws InputError for an unknown name or corrupt data.
const DriveCycle& standardDriveCycle(std::string_view name);

// The cycle a resolved scenario source stands for: "default" (the stand-in),
// a built-in schedule's name, or a file path (docs/method.md#test-cases).
DriveCycle loadCycleSource(const std::string& source);

}  // namespace tmsarch
