#pragma once
// The robot's stance GRF of one foot as the human data are treated
// (hallux_grf): force / body weight against % stance, so the two compare.
#include <vector>

#include "grf/force_stances.hpp"
#include "grf/profile.hpp"
#include "hallux/walk/walk_result.hpp"

namespace hallux::fit_toe {

using RobotStanceOptions = grf::ForceStanceOptions;

// Stances of foot `side` (0 left, 1 right) in the records: whole foot (sole +
// toe link), world x fore-aft (the walk goes +x), z up, in BW.
std::vector<grf::Stance> robot_stances(const std::vector<walk::TickRecord>& records, int side, double body_weight_n,
                                       const RobotStanceOptions& options);

}  // namespace hallux::fit_toe
