#include <iomanip>
#include <ostream>

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/model/Diagnostic.h"
#include "core/sim/DriveCycle.h"
#include "core/sim/StandardCycles.h"
#include "core/study/ScenarioCycles.h"

namespace tmsarch::cli {

int cycleCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CommandLine cl("cycle", "[FILE|NAME]",
                 "Prints the statistics of a drive cycle (CSV `time_s,speed_mph|speed_kmh` or EPA schedule text, or a "
                 "built-in schedule: UDDS, HWFET, US06, WLTC3b, default): duration, distance, mean and max speed, max "
                 "acceleration and stops. Without FILE, the built-in stand-in for US06.");
  cl.positionals("FILE|NAME", "drive-cycle file or built-in cycle name");
  int code = 0;
  if (!cl.parse(args, out, err, &code)) return code;
  if (cl.positional().size() > 1) {
    err << "tmsarch-cli cycle: give one drive-cycle file\n";
    return kExitBadInput;
  }
  DriveCycle cycle;
  try {
    cycle = cl.positional().empty() ? defaultDriveCycle()
                                    : loadCycleSource(resolveScenarioCyclePath(cl.positional()[0], ""));
  } catch (const InputError& e) {
    printDiagnostics(e, err);
    return kExitBadInput;
  }
  const DriveCycleStats s = cycleStats(cycle);
  out << std::fixed;
  const StandardCycle* standard = findStandardCycle(cycle.name);
  out << "cycle          " << cycle.name << (cycle.standIn ? " (stand-in: use the official schedule \"US06\")" : "")
      << (standard ? std::string(" (") + standard->title + ")" : std::string()) << "\n";
  out << "duration_s     " << std::setprecision(1) << s.duration_s << "\n";
  out << "distance_km    " << std::setprecision(3) << s.distance_km << "\n";
  out << "mean_kmh       " << std::setprecision(2) << s.meanSpeed_kmh << "\n";
  out << "max_kmh        " << std::setprecision(2) << s.maxSpeed_kmh << "\n";
  out << "max_accel_mps2 " << std::setprecision(3) << s.maxAcceleration_mps2 << "\n";
  out << "stops          " << s.stops << "\n";
  return kExitOk;
}

}  // namespace tmsarch::cli
