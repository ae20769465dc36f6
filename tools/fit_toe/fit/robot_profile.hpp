#pragma once
// The robot's stance GRF of one foot as the human data are treated
// (hallux_grf): force / body weight against % stance, so the two compare.
#include <cstddef>
#include <vector>

#include "grf/profile.hpp"
#include "hallux/walk/walk_result.hpp"

namespace hallux::fit_toe {

struct RobotStanceOptions {
  double threshold_n = 20.0;   // contact when the vertical force > this (the human method's 20 N)
  // The robot's heel often bounces off once after touchdown (~40 ms in the
  // air); contact gaps shorter than this are part of the stance.  Without it
  // the stance start jumps by 0.35 s between nearly equal walks.
  double max_gap_s = 0.1;
  double lowpass_hz = 20.0;    // zero-lag, as the human data, before resampling
  double min_duration_s = 0.25;
  std::size_t samples = 101;   // grid over 0-100 % stance
  // Only stances wholly inside [t_from, t_to] count (the middle of the walk).
  double t_from = 0.0, t_to = 1e9;
};

// Stances of foot `side` (0 left, 1 right) in the records: whole foot (sole +
// toe link), world x fore-aft (the walk goes +x), z up, in BW.  A run of
// force touching the first or last record is not a complete stance.
std::vector<grf::Stance> robot_stances(const std::vector<walk::TickRecord>& records, int side,
                                       double body_weight_n, const RobotStanceOptions& options);

}  // namespace hallux::fit_toe
