#pragma once
// A footstep list as text, for steering a running simulation by hand
// (hallux-send-footsteps).  One step a line, '#' starts a comment:
//
//     replace = true          # optional; true (default) drops queued steps
//     left  0.50  0.10        # side x y: sole centre on the ground, world, m
//     right 1.00 -0.10 5      # ... yaw in degrees (default 0)
//     left  1.50  0.10 0 0.12 0.8 0.3   # ... swing height, swing time, transfer time
//
// Omitted swing height and times take the given defaults.

#include <istream>
#include <string>
#include <vector>

#include "hallux/planner/footsteps.hpp"

namespace hallux::planner {

struct FootstepList {
  bool replace = true;
  std::vector<Footstep> steps;
};

// Throws ConfigError naming the source, line and problem.
FootstepList read_footsteps(std::istream& in, const std::string& source, const GaitParameters& defaults);
FootstepList read_footstep_file(const std::string& path, const GaitParameters& defaults);

}  // namespace hallux::planner
