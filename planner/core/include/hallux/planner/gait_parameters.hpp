#pragma once
// Gait parameters of a walk, with the paper's experiment as defaults
// (Agarwal & Popovic, sec. IV: 5 steps of 0.5 m, swing height 0.15 m, swing
// 0.70 s, transfer 0.25 s, left foot first) plus one closing step that brings
// the trailing foot next to the leading one.

#include <stdexcept>
#include <string>

namespace hallux::planner {

// Bad parameters or config input; what() names the key (and line) and the fix.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum Side : int { kLeft = 0, kRight = 1 };
inline int other(int side) { return 1 - side; }
const char* side_name(int side);

struct GaitParameters {
  int steps = 5;               // forward steps, not counting the closing step
  double step_length = 0.5;    // m, between successive footholds of opposite feet
  double step_width = 0.0;     // m between the sole centres; 0 = keep the initial stance
  double swing_height = 0.15;  // m, apex above the straight lift-off -> foothold line
  double swing_time = 0.70;    // s
  // The swing's end: straight down from touchdown_height at touchdown_speed
  // (0 = the bump lands at rest, SwingTrajectory).
  double touchdown_speed = 0.1;    // m/s (guess; the bump alone met the ground at ~0.4 m/s: 2.5 BW impacts)
  double touchdown_height = 0.01;  // m
  double transfer_time = 0.25;     // s, double support before each step
  // The first transfer starts from rest, where the ICP must leave the CMP; a
  // longer one keeps the CMP that does this inside the feet.
  double initial_transfer_time = 0.8;
  double final_transfer_time = 1.0;  // s, ICP into the rest point after the last step
  int first_side = kLeft;
  bool closing_step = true;
  int preview_steps = 4;     // CMP way-points planned this many steps ahead (0 = all)
  double start_delay = 1.0;  // s of standing before the first step (node)
  double com_height = 0.0;   // m for omega = sqrt(g / z); 0 = from the standing CoM
  double gravity = 9.81;     // m/s^2
  // Flat foot only: fraction of the sole length treated as "toe" when placing
  // the CMPs, so both models get their CMPs at the same place (the toe model's
  // split is the same 25 % of the foot; see plant/models/README.md).
  double toe_fraction = 0.25;
  bool replan_at_touchdown = true;  // node: shift the plan to measured footholds
  // Turning: the heading changes by this much at every forward step (deg,
  // + to the left), the walk following an arc; the closing step keeps the
  // last heading.
  double turn_deg = 0.0;
  // Terrain: a swing apex is raised until the sole clears every edge between
  // lift-off and touchdown by this much (m).
  double swing_clearance = 0.05;
  // Step adjustment (node): when the measured ICP leaves the reference by more
  // than step_adjust_threshold, the next foothold moves by the ICP error
  // carried to the end of the current phase, e^(omega (t_end - t)) times
  // step_adjust_gain, at most step_adjust_max in all per step, no closer than
  // step_adjust_min_width to the stance foot's centre line; the ICP reference
  // restarts from the measured one.  A step that would move by less than
  // half the threshold stays (at its limit, say).  A swing with less than
  // step_adjust_min_time left keeps its target and the step after it moves.
  bool step_adjust = false;
  double step_adjust_threshold = 0.06;  // m (the default walks stray up to ~5 cm)
  double step_adjust_gain = 1.0;
  double step_adjust_max = 0.3;         // m
  double step_adjust_min_width = 0.15;  // m
  double step_adjust_min_time = 0.2;    // s

  // Throws ConfigError naming the first bad value.
  void validate() const;
};

}  // namespace hallux::planner
