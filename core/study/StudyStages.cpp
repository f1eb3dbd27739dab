#include "core/study/StudyStages.h"

#include "core/hydraulics/FlowCheckedValves.h"
#include "core/plant/PlantBuilder.h"
#include "core/sim/Simulator.h"
#include "core/sim/StandardCycles.h"

namespace tmsarch {

StudyStages defaultStudyStages() {
  StudyStages s;
  s.enumerate = enumerateArchitectures;
  // The minimum valve set, extended until every group component carries flow
  // (docs/method.md#valve-placement).
  s.placeValves = [](const Project& p, Architecture& a) { placeValvesWithFlowCheck(p, a); };
  s.verify = verifyArchitecture;
  s.buildPlant = buildPlant;
  // The simulation needs only the plant; the architecture is there for the
  // stages tests substitute, which fail or count by architecture.
  s.simulate = [](const Project& p, const Architecture&, const PlantNetwork& plant, const Scenario& sc,
                  const DriveCycle& cycle,
                  const CancelFlag* cancel) { return simulateScenario(p, plant, sc, cycle, cancel); };
  s.loadCycle = loadCycleSource;
  return s;
}

}  // namespace tmsarch
