#pragma once
// Capture-point step adjustment: where the next foothold goes when the
// measured ICP has left the reference.  Under the planned CMP an ICP error e
// grows as e^(omega t) (xi_dot = omega (xi - r)); carried to the end of the
// current phase it is the shift that lets the rest of the plan take the
// robot from where it will be.  The shift is scaled by a gain, limited in
// total per step (the leg's reach), and kept from crossing towards the
// stance foot.

#include <Eigen/Core>

#include "hallux/planner/footsteps.hpp"

namespace hallux::planner {

struct StepAdjustOptions {
  bool enabled = false;
  double threshold = 0.06;  // m of ICP error before a step moves
  double gain = 1.0;
  double max_shift = 0.3;   // m, total per step
  double min_width = 0.15;  // m from the stance foot's centre line (or the planned width if narrower)
  double min_time = 0.2;    // s of swing left to move the swinging foot
};

StepAdjustOptions step_adjust_options(const GaitParameters& params);

// The total shift (world xy) of a foothold whose planned place (before any
// shift) is `planned`, beside `stance`, that has been shifted by
// `shifted_so_far`, for an ICP error `error` with `seconds_left` to the end
// of the current phase.
Eigen::Vector2d step_shift(const Foothold& planned, const Foothold& stance, const Eigen::Vector2d& shifted_so_far,
                           const Eigen::Vector2d& error, double seconds_left, double omega,
                           const StepAdjustOptions& options);

}  // namespace hallux::planner
