#pragma once
// Stance-normalised GRF: force / body weight against % stance.
#include <cstddef>
#include <string>
#include <vector>

#include "grf/layout.hpp"

namespace hallux::grf {

// g used for BW = m g; 9.81 as in the documented method (docs/human-grf.md).
constexpr double kGravity = 9.81;

// One stance on the fixed grid, hallux frame: x fore-aft (+ = direction of
// progression, so braking is negative), z vertical; both in BW.
struct Stance {
  std::string file, channel;
  Foot foot = Foot::unknown;
  double t_on = 0, t_off = 0;  // s
  double body_weight_n = 0;
  bool fore_aft_flipped = false;  // the file's +x pointed backwards (see GrfOptions)
  std::vector<double> vertical, fore_aft;
  double duration() const { return t_off - t_on; }
};

// Mean and SD (n-1; 0 for a single stance) per grid sample.
struct Profile {
  std::vector<double> percent;
  std::vector<double> vertical_mean, vertical_sd, fore_aft_mean, fore_aft_sd;
  std::size_t n_stances = 0;
  double stance_s_mean = 0, stance_s_sd = 0;
};

// Throws GrfError if `stances` is empty or their grids differ.
Profile average(const std::vector<Stance>& stances);

}  // namespace hallux::grf
