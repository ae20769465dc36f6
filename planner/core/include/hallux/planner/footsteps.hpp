#pragma once
// Footholds and the default footstep plan.  A foothold is the pose of a
// foot's *sole frame*: origin at the sole centre (mean of the foot's contact
// points, toe link included, toe at 0) on the ground, axes those of the foot
// link, as footstep_t.position means it.  Flat ground: a position and a yaw.

#include <Eigen/Geometry>
#include <vector>

#include "hallux/model/robot_model.hpp"
#include "hallux/model/robot_pose.hpp"
#include "hallux/planner/gait_parameters.hpp"

namespace hallux::planner {

struct Foothold {
  int side = kLeft;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world
  double yaw = 0.0;                                    // rad about world z
  Eigen::Vector2d xy() const { return position.head<2>(); }
  // A point given in the sole frame's ground plane, in world.
  Eigen::Vector2d to_world(const Eigen::Vector2d& local) const;
};

struct Footstep {
  Foothold foothold;
  double swing_height = 0.15;
  double swing_time = 0.70;
  double transfer_time = 0.25;  // double support before this step's swing
};

// Where both feet stand in the given posture (sole frames of the foot links).
std::vector<Foothold> footholds_from_pose(const model::RobotModel& model, const model::RobotPose& pose);

// The default plan: `steps` alternating steps of step_length along the
// initial heading from the mean of the two feet, starting with first_side,
// then (closing_step) the other foot beside the last one.  The first step's
// transfer is initial_transfer_time.  With turn_deg the heading turns by that
// much at each step: the point between the feet moves step_length along
// chords of an arc and each foot is turned to the new heading.
std::vector<Footstep> make_footsteps(const Foothold initial[2], const GaitParameters& params);

// The rigid ground motion (yaw about z, then a shift) that takes `from` onto
// `to`, applied to `f`: how the rest of a plan follows a displaced foothold.
Foothold move_with(const Foothold& f, const Foothold& from, const Foothold& to);

}  // namespace hallux::planner
