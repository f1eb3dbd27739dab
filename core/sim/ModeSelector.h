#pragma once

#include <vector>

#include "core/model/Mode.h"

namespace tmsarch {

// The measured state the supervisor reads (docs/method.md#mode-selection).
struct SupervisorInputs {
  double ambient_C = 0;
  double cabinSetpoint_C = 20;
  double battery_C = 0;
  double drivetrainMax_C = 0;
  VehicleState vehicle = VehicleState::Driving;
};

// Supervisory mode selection from the modes' condition data, with
// hysteresis and a minimum dwell time. The current mode is kept while its
// bands widened by the hysteresis still hold. When it is left, a quantity
// counts as having crossed a threshold only once it is past it by the
// hysteresis: quantities still inside the current mode's widened band keep
// that slack when the other modes are tested, in project order.
class ModeSelector {
 public:
  struct Candidate {
    int id;  // caller's handle (plant mode index)
    ModeConditions conditions;
  };
  ModeSelector(std::vector<Candidate> candidates, double hysteresis_K, double minDwell_s);

  // How far the state lies outside a mode's conditions (0 when it matches;
  // infinite when vehicle state or cabin need differ). `widen` relaxes the
  // temperature bands.
  static double violation(const ModeConditions& c, const SupervisorInputs& in, double widen);

  // Mode at the start: the first candidate that matches, else the least
  // violated one; -1 when no candidate fits the vehicle state at all.
  int initial(const SupervisorInputs& in) const;
  // Mode for the next sample, given the current one and the time spent in it.
  int next(int current, double timeInMode_s, const SupervisorInputs& in) const;

 private:
  const Candidate* find(int id) const;
  std::vector<Candidate> candidates_;
  double hysteresis_, dwell_;
};

}  // namespace tmsarch
