#include <iomanip>
#include <ostream>

#include "CommandLine.h"
#include "Commands.h"
#include "model/Diagnostic.h"
#include "sim/DriveCycle.h"

namespace tmsarch::cli {

int cycleCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CommandLine cl("cycle", "[FILE]",
                 "Prints the statistics of a drive cycle (CSV `time_s,speed_mph|speed_kmh` or EPA schedule text): "
                 "duration, distance, mean and max speed, max acceleration and stops. Without FILE, the built-in "
                 "stand-in for US06.");
  cl.positionals("FILE", "drive-cycle file");
  int code = 0;
  if (!cl.parse(args, out, err, &code)) return code;
  if (cl.positional().size() > 1) {
    err << "tmsarch-cli cycle: give one drive-cycle file\n";
    return kExitBadInput;
  }
  DriveCycle cycle;
  try {
    cycle = cl.positional().empty() ? defaultDriveCycle() : loadDriveCycle(cl.positional()[0]);
  } catch (const InputError& e) {
    err << formatDiagnostics(e.diagnostics()) << "\n";
    return kExitBadInput;
  }
  const DriveCycleStats s = cycleStats(cycle);
  out << std::fixed;
  out << "cycle          " << cycle.name << (cycle.standIn ? " (stand-in: replace with the official EPA file)" : "")
      << "\n";
  out << "duration_s     " << std::setprecision(1) << s.duration_s << "\n";
  out << "distance_km    " << std::setprecision(3) << s.distance_km << "\n";
  out << "mean_kmh       " << std::setprecision(2) << s.meanSpeed_kmh << "\n";
  out << "max_kmh        " << std::setprecision(2) << s.maxSpeed_kmh << "\n";
  out << "max_accel_mps2 " << std::setprecision(3) << s.maxAcceleration_mps2 << "\n";
  out << "stops          " << s.stops << "\n";
  return kExitOk;
}

}  // namespace tmsarch::cli
