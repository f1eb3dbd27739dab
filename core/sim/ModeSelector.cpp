#include "core/sim/ModeSelector.h"

#include <cmath>
#include <limits>

namespace tmsarch {
namespace {

double outside(const Band& b, double t, double widen) {
  if (t < b.lo - widen) return b.lo - widen - t;
  if (t > b.hi + widen) return t - b.hi - widen;
  return 0.0;
}

}  // namespace

ModeSelector::ModeSelector(std::vector<Candidate> candidates, double hysteresis_K, double minDwell_s)
    : candidates_(std::move(candidates)), hysteresis_(hysteresis_K), dwell_(minDwell_s) {}

double ModeSelector::violation(const ModeConditions& c, const SupervisorInputs& in, double widen) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  if (c.vehicle != in.vehicle) return kNever;
  if (in.vehicle == VehicleState::Driving) {
    const CabinNeed need = in.cabinSetpoint_C >= in.ambient_C ? CabinNeed::Heat : CabinNeed::Cool;
    if (c.cabin != need) return kNever;
  }
  return outside(c.ambient_C, in.ambient_C, widen) + outside(c.battery_C, in.battery_C, widen) +
         outside(c.drivetrain_C, in.drivetrainMax_C, widen);
}

const ModeSelector::Candidate* ModeSelector::find(int id) const {
  for (const auto& c : candidates_)
    if (c.id == id) return &c;
  return nullptr;
}

int ModeSelector::initial(const SupervisorInputs& in) const {
  int best = -1;
  double bestViolation = std::numeric_limits<double>::infinity();
  for (const auto& c : candidates_) {
    const double v = violation(c.conditions, in, 0.0);
    if (v == 0.0) return c.id;
    if (v < bestViolation) {
      bestViolation = v;
      best = c.id;
    }
  }
  return best;
}

int ModeSelector::next(int current, double timeInMode_s, const SupervisorInputs& in) const {
  if (timeInMode_s < dwell_) return current;
  const Candidate* cur = find(current);
  if (!cur) return initial(in);
  if (violation(cur->conditions, in, hysteresis_) == 0.0) return current;
  // A quantity has crossed a threshold only once it is past it by the
  // hysteresis: those still inside the current mode's widened band keep that
  // slack when the candidates are tested (a Schmitt trigger per quantity).
  const ModeConditions& c = cur->conditions;
  const double slackAmbient = outside(c.ambient_C, in.ambient_C, hysteresis_) == 0.0 ? hysteresis_ : 0.0;
  const double slackBattery = outside(c.battery_C, in.battery_C, hysteresis_) == 0.0 ? hysteresis_ : 0.0;
  const double slackDrivetrain = outside(c.drivetrain_C, in.drivetrainMax_C, hysteresis_) == 0.0 ? hysteresis_ : 0.0;
  int best = -1;
  double bestViolation = std::numeric_limits<double>::infinity();
  for (const auto& cand : candidates_) {
    const ModeConditions& k = cand.conditions;
    if (std::isinf(violation(k, in, 0.0))) continue;  // other vehicle state or cabin need
    const double v = outside(k.ambient_C, in.ambient_C, slackAmbient) +
                     outside(k.battery_C, in.battery_C, slackBattery) +
                     outside(k.drivetrain_C, in.drivetrainMax_C, slackDrivetrain);
    if (v == 0.0) return cand.id;
    if (v < bestViolation) {
      bestViolation = v;
      best = cand.id;
    }
  }
  return best < 0 ? current : best;
}

}  // namespace tmsarch
