#pragma once
// The straight-leg knee state machine of one leg (paper section III-D,
// Fig. 2; Griffin et al. 2017):
//   Straighten --20 % of swing time in the state--> Straight
//   Straight   --the other leg past 50 % of its swing--> Collapse
//   Collapse   --the other foot's heel strike--> Bent
//   Bent       --40 % of this leg's own swing--> Straight
//   touchdown of this leg --> Straighten; lift-off --> Bent (if not already)
// Each state has a desired knee angle (0, 0, 0.3, 1.5 rad) that becomes a
// null-space joint objective.  "Straight -> Collapse at 50 %" is read as the
// other leg's swing phase, since the Collapse comes late in this leg's stance
// (that leg swings while this one stands).

#include <array>

namespace hallux::controller {

enum class KneeState : int { Straighten = 0, Straight = 1, Collapse = 2, Bent = 3 };
const char* to_string(KneeState s);

struct KneeStateParameters {
  std::array<double, 4> knee = {0.0, 0.0, 0.3, 1.5};  // rad, per KneeState (paper)
  double straighten_to_straight = 0.2;                // fraction of swing time spent in Straighten
  double straight_to_collapse = 0.5;                  // other leg's swing phase
  double bent_to_straight = 0.4;                      // own swing phase
};

class KneeStateMachine {
 public:
  explicit KneeStateMachine(const KneeStateParameters& p = {}) : p_(p) {}
  void reset(KneeState s, double t) { state_ = s, entered_ = t; }
  // Events, in the order they happen within a tick.
  void own_touchdown(double t) { enter(KneeState::Straighten, t); }
  void own_liftoff(double t) {
    if (state_ != KneeState::Bent) enter(KneeState::Bent, t);
  }
  void other_touchdown(double t) {
    if (state_ == KneeState::Collapse) enter(KneeState::Bent, t);
  }
  // Time-based transitions.  Phases are 0..1, or < 0 when that leg is not
  // swinging; swing_time > 0.
  void update(double t, double swing_time, double own_swing_phase, double other_swing_phase);

  KneeState state() const { return state_; }
  double entered() const { return entered_; }
  double desired_knee() const { return p_.knee[static_cast<int>(state_)]; }
  const KneeStateParameters& parameters() const { return p_; }

 private:
  void enter(KneeState s, double t) { state_ = s, entered_ = t; }
  KneeStateParameters p_;
  KneeState state_ = KneeState::Straight;
  double entered_ = 0.0;
};

}  // namespace hallux::controller
