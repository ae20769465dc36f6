#pragma once
// Robot minus human, on the normalised stance axis: the vector Ceres squares.
#include <Eigen/Core>

#include "fit/simulation.hpp"
#include "grf/profile.hpp"

namespace hallux::fit_toe {

struct ResidualOptions {
  double w_vertical = 1.0;  // weight of the vertical profile (BW)
  double w_fore_aft = 1.0;  // weight of the fore-aft profile (BW); it is ~5x smaller than the vertical
  // A walk that fell (or gave no stance) gets every entry = fall_penalty x
  // (1 + the share of the run it did not reach): far above any walking
  // profile's error (|error| << 1 BW), the same for every fall at the same
  // time, and continuous in the fall time, so a fall is a slope, not a cliff.
  double fall_penalty = 2.0;  // BW
};

// 2n entries (vertical, then fore-aft) of w (robot - human) / sqrt(n), so the
// cost 0.5 |r|^2 is half the weighted mean squared error in BW^2.  The
// reference's grid sets n; the robot's profile must be on the same grid.
Eigen::VectorXd residuals(const Simulation& sim, const grf::Profile& human, const ResidualOptions& options);

inline double cost_of(const Eigen::VectorXd& r) { return 0.5 * r.squaredNorm(); }

}  // namespace hallux::fit_toe
