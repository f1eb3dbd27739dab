#pragma once

#include <functional>
#include <string>

#include "core/enumerate/Enumerator.h"
#include "core/model/Architecture.h"
#include "core/model/Progress.h"
#include "core/model/Project.h"
#include "core/plant/PlantNetwork.h"
#include "core/sim/DriveCycle.h"
#include "core/sim/ScenarioResult.h"
#include "core/study/Study.h"
#include "core/verify/Verifier.h"

namespace tmsarch {

// The stages the study ties together, as replaceable functions: runStudy uses
// the real ones; tests substitute stages that fail, stall or count calls to
// check the pipeline's own guarantees (isolation, cancellation, ordering).
struct StudyStages {
  std::function<EnumerationResult(const Project&, const EnumerationOptions&, const ProgressCallback&,
                                  const CancelFlag*)>
      enumerate;
  // Places the valves and sets Architecture::complexity from them.
  std::function<void(const Project&, Architecture&)> placeValves;
  std::function<VerificationReport(const Project&, const Architecture&)> verify;
  std::function<PlantNetwork(const Project&, const Architecture&)> buildPlant;
  std::function<ScenarioResult(const Project&, const Architecture&, const PlantNetwork&, const Scenario&,
                               const DriveCycle&, const CancelFlag*)>
      simulate;
  // A resolved source (resolveScenarioCyclePath): "default" is the built-in
  // stand-in, "UDDS", "HWFET", "US06", "WLTC3b" the shipped schedules;
  // anything else a file path (already resolved against
  // StudyOptions::projectDir). Throws InputError.
  std::function<DriveCycle(const std::string&)> loadCycle;
};

// The real stages.
StudyStages defaultStudyStages();

StudyResult runStudyWith(const StudyStages& stages, const Project& project, const StudyOptions& options,
                         const StudyCallbacks& callbacks, const CancelFlag* cancel);

}  // namespace tmsarch
