#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/Architecture.h"
#include "core/model/Project.h"

namespace tmsarch {

// A component of a group whose flow in a mode is below the minimum
// (docs/method.md#valve-placement, flow check).
struct StarvedComponent {
  int mode = 0;  // mode number
  int component = -1;
  double flow_Lpm = 0;
  std::string reason;  // "mode 3: DT of group {BAT,DT,RAD2} carries no flow (-0.0536 L/min)"
};

// Thrown when no closable line restores the flow of a starved component; the
// message is the located reason without the architecture's id, so that a
// study can count architectures by reason.
class FlowStarvationError : public std::runtime_error {
 public:
  explicit FlowStarvationError(const std::string& reason) : std::runtime_error(reason) {}
};

struct FlowCheckOptions {
  // The verifier's minimum (VerificationOptions::minGroupFlow_Lpm): placement
  // aims at what verification accepts.
  double minGroupFlow_Lpm = 0.1;
};

// Every group component of `arch` (valves and schedule placed) that carries
// less than the minimum flow in some mode, in mode order then plant order.
// A mode whose plant or hydraulics cannot be solved gives none: the verifier
// reports those.
std::vector<StarvedComponent> starvedComponents(const Project& project, const Architecture& arch,
                                                const FlowCheckOptions& options = {});

// Valve placement with the hydraulic check (docs/method.md#valve-placement,
// flow check): the minimum valve set (placeValves), then, while a group
// component is starved in some mode, one more valve on the unvalved,
// non-preserved line whose closing leaves the fewest starved components
// (ties: the lowest line id); valves added this way that turn out not to be
// needed are taken back (last added first). Fills valves, schedule and
// complexity. The minimum is kept unchanged when nothing starves.
// Throws FlowStarvationError when a component starves even with every line
// valved (only the preserved lines open), InputError as placeValves does.
void placeValvesWithFlowCheck(const Project& project, Architecture& arch, const FlowCheckOptions& options = {});

}  // namespace tmsarch
