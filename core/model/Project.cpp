#include "core/model/Project.h"

namespace tmsarch {

int Project::componentIndex(std::string_view id) const {
  for (std::size_t i = 0; i < components.size(); ++i)
    if (components[i].id == id) return static_cast<int>(i);
  return -1;
}

int Project::modeIndex(int modeNumber) const {
  for (std::size_t i = 0; i < modes.size(); ++i)
    if (modes[i].number == modeNumber) return static_cast<int>(i);
  return -1;
}

const Scenario* Project::findScenario(std::string_view scenarioName) const {
  for (const auto& s : scenarios)
    if (s.name == scenarioName) return &s;
  return nullptr;
}

bool sameStudyInputs(const Project& a, const Project& b) {
  Project withoutBrushes = b;
  withoutBrushes.brushes = a.brushes;
  return a == withoutBrushes;
}

}  // namespace tmsarch
