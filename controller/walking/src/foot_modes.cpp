#include "hallux/controller/foot_modes.hpp"

namespace hallux::controller {

const char* to_string(FootMode m) {
  switch (m) {
    case FootMode::Support: return "support";
    case FootMode::ToeOff: return "toe-off";
    case FootMode::Swing: return "swing";
    case FootMode::Landing: return "landing";
  }
  return "?";
}

FootEvents FootModeTracker::update(int side, const WalkingCommand& cmd, bool in_contact, bool toe_off_ready, double t) {
  FootEvents ev;
  const bool swinging = cmd.walking() && cmd.swing_side == side;
  const bool toe_off = cmd.walking() && cmd.support == PlanSupport::Double && cmd.toe_off[side];
  if (!swinging) landed_early_ = false;
  switch (mode_) {
    case FootMode::Support:
    case FootMode::ToeOff:
      if (swinging && !landed_early_) {
        mode_ = FootMode::Swing;
        ev.liftoff = true;
      } else {
        const bool rolling = mode_ == FootMode::ToeOff || toe_off_ready;
        mode_ = toe_off && rolling ? FootMode::ToeOff : FootMode::Support;
      }
      break;
    case FootMode::Swing:
      if (swinging && in_contact && cmd.swing_phase >= p_.earliest_touchdown_phase) {
        mode_ = FootMode::Support;
        ev.touchdown = true;
        landed_early_ = true;  // the rest of this swing in the plan is spent standing
      } else if (!swinging) {
        mode_ = FootMode::Landing;
        landing_since_ = t;
      }
      break;
    case FootMode::Landing:
      if (in_contact) {
        mode_ = FootMode::Support;
        ev.touchdown = true;
      }
      break;
  }
  if (mode_ == FootMode::Swing) last_swing_ = cmd.swing;
  return ev;
}

}  // namespace hallux::controller
