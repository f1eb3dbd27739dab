#pragma once

#include <string>
#include <vector>

#include "core/model/Project.h"

namespace tmsarch {

// Climate presets that generate a market's test suite from a project's modes
// (docs/method.md#test-cases): -20, -10, 0, 35 and 45 degC.
const std::vector<int>& climatePresets();

// "minus20C", "0C", "plus35C": the prefix of the suite's scenario names.
std::string climateLabel(int ambient_C);

// The suite of one preset, in this order: a fixed test per driving mode whose
// ambient band holds the preset (mode order), a charging test per charging
// mode whose band holds it, and one dynamic test on `cycle`. Start
// temperatures, setpoints, solar load and durations follow the rules of
// docs/method.md#test-cases. Throws InputError for a temperature that is no
// preset.
std::vector<Scenario> climateSuite(const Project& project, int ambient_C, const std::string& cycle = "US06");

// `project` with `scenarios` merged in: one with the name of an existing
// scenario replaces it in place, the others are appended in order.
Project withScenarios(Project project, const std::vector<Scenario>& scenarios);

}  // namespace tmsarch
