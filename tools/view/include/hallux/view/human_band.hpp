#pragma once
// The human GRF the plots show under the robot's left-foot force, per stance
// (% stance, BW), laid over each of the robot's complete left stances:
// the mean and SD of the stances in human GRF files (hallux_grf), or, with
// no file, the built-in normal-walking reference (a curve, no spread).

#include <string>
#include <vector>

#include "grf/profile.hpp"

namespace hallux::view {

struct HumanBand {
  grf::Profile profile;
  std::string description;
  bool has_spread = false;  // SD from measured stances (not the built-in curve)
};

// Throws ViewError naming the file for anything hallux_grf refuses.
HumanBand load_human_band(const std::vector<std::string>& files);

}  // namespace hallux::view
