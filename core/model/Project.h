#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/model/Component.h"
#include "core/model/MetricBrush.h"
#include "core/model/Mode.h"
#include "core/model/ObjectiveSpec.h"
#include "core/model/Scenario.h"
#include "core/model/SimulationParameters.h"
#include "core/model/StudySettings.h"
#include "core/model/TuningSettings.h"
#include "core/model/Uncertainty.h"

namespace tmsarch {

// Everything a study needs, as the user states it. Value type: the GUI edits
// a copy and hands an immutable snapshot to background work.
struct Project {
  static constexpr int kSchemaVersion = 3;  // docs/file-formats.md: raised with every incompatible change

  std::string name;
  std::string description;
  std::vector<Component> components;
  // Component ids in the order used to pick a group's driving pump when
  // several qualify (docs/method.md#modes-and-groups).
  std::vector<std::string> pumpPriority;
  std::vector<Mode> modes;
  std::vector<Scenario> scenarios;
  SimulationParameters parameters;
  StudySettings study;
  UncertaintySettings uncertainty;  // the robust front (docs/method.md#robust-front)
  TuningSettings tuning;            // the inner loop that tunes each candidate's control (docs/method.md#tuning)
  // What the architectures are ranked by (docs/method.md#objective). Unset:
  // the file states none (written before objectives were saved); the study
  // then uses the paper's Eq. 9 and says so (objectiveOf, objectiveNote).
  std::optional<ObjectiveSpec> objective;
  // What the parallel-coordinates view selects; every brush must hold (they
  // AND together). Not an input of the study (sameStudyInputs).
  std::vector<MetricBrush> brushes;

  int componentIndex(std::string_view id) const;  // -1 when unknown
  int modeIndex(int modeNumber) const;            // -1 when unknown
  const Scenario* findScenario(std::string_view scenarioName) const;

  bool operator==(const Project&) const = default;
};

// The objective a study of `project` ranks by: its own, or Eq. 9 when it
// states none.
ObjectiveSpec objectiveOf(const Project& project);
// What to tell the user when the project states no objective; empty when it does.
std::string objectiveNote(const Project& project);

// Equal but for the brushes: results computed for one project are the
// results of the other.
bool sameStudyInputs(const Project& a, const Project& b);

}  // namespace tmsarch
