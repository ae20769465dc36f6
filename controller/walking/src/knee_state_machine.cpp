#include "hallux/controller/knee_state_machine.hpp"

namespace hallux::controller {

const char* to_string(KneeState s) {
  switch (s) {
    case KneeState::Straighten: return "straighten";
    case KneeState::Straight: return "straight";
    case KneeState::Collapse: return "collapse";
    case KneeState::Bent: return "bent";
  }
  return "?";
}

void KneeStateMachine::update(double t, double swing_time, double own_swing_phase, double other_swing_phase) {
  switch (state_) {
    case KneeState::Straighten:
      if (swing_time > 0.0 && t - entered_ >= p_.straighten_to_straight * swing_time) enter(KneeState::Straight, t);
      break;
    case KneeState::Straight:
      if (own_swing_phase < 0.0 && other_swing_phase >= p_.straight_to_collapse) enter(KneeState::Collapse, t);
      break;
    case KneeState::Bent:
      if (own_swing_phase >= p_.bent_to_straight) enter(KneeState::Straight, t);
      break;
    case KneeState::Collapse: break;  // leaves on the other foot's touchdown (or this foot's lift-off)
  }
}

}  // namespace hallux::controller
