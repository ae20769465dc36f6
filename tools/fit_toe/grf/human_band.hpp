#pragma once
// People's stance GRF, mean and SD per % of stance: the band a robot's
// stance is drawn over and measured against.
#include "grf/profile.hpp"

namespace hallux::grf {

// 39 stances of 19 force-plate files, 0.74-2.20 m/s (docs/human-grf.md);
// 101 points over 0-100 % stance, body weights.
Profile human_band();

}  // namespace hallux::grf
