#pragma once
// CMP way-points on a foothold (the paper, sec. III-B and Fig. 1): the entry
// CMP at the geometric centre of the sole *excluding* the toe link, the exit
// CMP at the toe joint axis, both on the foot's centre line.  Computed from the
// model, as offsets in the sole frame (see footsteps.hpp):
//
// * toe model: entry = mean of the heel part's sole contact points; exit = the
//   toe joint origin projected on the sole plane.
// * flat model: the same places on its sole, from the `sole` collision box
//   (else the contact points' extent): the sole is split at
//   (1 - toe_fraction) of its length, entry at the centre of the part behind
//   the split, exit at the split.
//
// The centre line is the sole frame's x axis through the sole centre, so both
// offsets have y = 0 up to the model's lateral asymmetry, which is dropped.

#include <Eigen/Core>

#include "hallux/model/robot_model.hpp"

namespace hallux::planner {

struct FootCmpOffsets {
  Eigen::Vector2d entry = Eigen::Vector2d::Zero();  // sole frame (x forward, y left)
  Eigen::Vector2d exit = Eigen::Vector2d::Zero();
  // The same two points in the foot link frame, on the sole plane (the same
  // numbers for both models of one robot, whose sole-frame origins differ).
  Eigen::Vector3d entry_in_foot = Eigen::Vector3d::Zero(), exit_in_foot = Eigen::Vector3d::Zero();
  // Sole extent along x in the sole frame (for plots and checks).
  double sole_back = 0.0, sole_front = 0.0, sole_half_width = 0.0;
};

// Throws model::ModelError when the foot has no contact points.
FootCmpOffsets compute_cmp_offsets(const model::RobotModel& model, int side, double toe_fraction);

}  // namespace hallux::planner
