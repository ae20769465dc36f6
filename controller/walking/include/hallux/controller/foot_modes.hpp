#pragma once
// What each foot is doing, from the plan and the measured contact:
//   Support  whole sole may push; the foot is held where it landed
//   ToeOff   terminal stance: only the toe link (toe model) or the sole's
//            front edge (flat foot) may push; the foot pivots there
//   Swing    following the planner's swing trajectory, no force
//   Landing  the plan's swing is over but the foot has not touched down yet:
//            it keeps descending slowly until the plant reports contact
// Contact switching is driven by the plan and confirmed by measured contact:
// a swing foot becomes Support on touchdown once it is late in its swing.

#include "hallux/controller/walking_command.hpp"

namespace hallux::controller {

enum class FootMode : int { Support = 0, ToeOff = 1, Swing = 2, Landing = 3 };
const char* to_string(FootMode m);

struct FootEvents {
  bool touchdown = false;
  bool liftoff = false;
};

struct FootModeParameters {
  double earliest_touchdown_phase = 0.7;  // swing phase after which contact ends the swing (a guess)
  double landing_speed = 0.1;             // m/s down while Landing: the swing's touchdown speed (a guess)
};

class FootModeTracker {
 public:
  explicit FootModeTracker(const FootModeParameters& p = {}) : p_(p) {}
  // toe_off_ready: the controller's condition for rolling onto the toes (the
  // desired CMP has reached the pivot); once rolling the foot stays there
  // until it lifts off.
  FootEvents update(int side, const WalkingCommand& cmd, bool in_contact, bool toe_off_ready, double t);
  FootMode mode() const { return mode_; }
  // The last swing target (Landing continues from it).
  const SwingTarget& last_swing() const { return last_swing_; }
  double landing_since() const { return landing_since_; }
  void reset() { mode_ = FootMode::Support, landed_early_ = false; }

 private:
  FootModeParameters p_;
  FootMode mode_ = FootMode::Support;
  SwingTarget last_swing_;
  double landing_since_ = 0.0;
  bool landed_early_ = false;
};

}  // namespace hallux::controller
