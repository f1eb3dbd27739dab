#include "hydraulics/FlowCheckedValves.h"
#include "plant/PlantBuilder.h"
#include "sim/Simulator.h"
#include "sim/StandardCycles.h"
#include "study/StudyStages.h"

namespace tmsarch {

StudyStages defaultStudyStages() {
  StudyStages s;
  s.enumerate = enumerateArchitectures;
  // The minimum valve set, extended until every group component carries flow
  // (docs/method.md#valve-placement).
  s.placeValves = [](const Project& p, Architecture& a) { placeValvesWithFlowCheck(p, a); };
  s.verify = verifyArchitecture;
  s.buildPlant = buildPlant;
  s.simulate = [](const Project& p, const Architecture&, const PlantNetwork& plant, const Scenario& sc,
                  const DriveCycle& cycle,
                  const CancelFlag* cancel) { return simulateScenario(p, plant, sc, cycle, cancel); };
  s.loadCycle = loadCycleSource;
  return s;
}

// Lives beside the real stages so that programs using only runStudyWith
// (the pipeline tests) do not need them at link time.
StudyResult runStudy(const Project& project, const StudyOptions& options, const StudyCallbacks& callbacks,
                     const CancelFlag* cancel) {
  return runStudyWith(defaultStudyStages(), project, options, callbacks, cancel);
}

}  // namespace tmsarch
