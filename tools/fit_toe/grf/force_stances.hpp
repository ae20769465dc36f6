#pragma once
// Stances of one foot from a sampled force signal (a simulation's, or any
// single-foot channel), treated as the human data are: contact while the raw
// vertical force is above a threshold, short gaps joined, a zero-lag
// low-pass before resampling onto the % stance grid, forces in body weights.
#include <cstddef>
#include <vector>

#include "grf/profile.hpp"

namespace hallux::grf {

struct ForceStanceOptions {
  double threshold_n = 20.0;  // contact when the vertical force > this (the human method's 20 N)
  // A heel that bounces off once after touchdown (a robot's ~40 ms in the
  // air) is part of the stance: gaps up to this are joined.
  double max_gap_s = 0.1;
  double lowpass_hz = 20.0;  // zero-lag, as the human data
  double min_duration_s = 0.25;
  std::size_t samples = 101;        // grid over 0-100 % stance
  double t_from = 0.0, t_to = 1e9;  // only stances wholly inside count
};

// A stance with its raw samples kept beside the normalised profile.
struct ForceStance {
  Stance profile;                                                // filtered, BW, on the % grid
  std::size_t first = 0, last = 0;                               // first and last raw sample above the threshold
  std::vector<double> filtered_vertical_n, filtered_fore_aft_n;  // the whole signal's filtered values at first..last
};

// t increasing; vertical and fore_aft in N (fore-aft + = the walking
// direction).  A run touching the first or last sample is cut by the
// recording and not a complete stance.
std::vector<ForceStance> stances_from_forces(const std::vector<double>& t, const std::vector<double>& vertical,
                                             const std::vector<double>& fore_aft, double body_weight_n,
                                             const ForceStanceOptions& options);

}  // namespace hallux::grf
