#pragma once
// Forward kinematics on a RobotModel with plain Eigen (for the renderer,
// planner and tests; the controller and plant use Simbody's own).

#include <Eigen/Geometry>
#include <vector>

#include "hallux/model/robot_model.hpp"

namespace hallux::model {

// World pose of every link, indexed like model.links.  `base` is the root
// link's pose in world; q holds one angle per model joint.
std::vector<Eigen::Isometry3d> forward_kinematics(const RobotModel& model, const Eigen::Isometry3d& base,
                                                  const Eigen::VectorXd& q);

// Centre of mass of the whole robot in world for the given link poses.
Eigen::Vector3d centre_of_mass(const RobotModel& model, const std::vector<Eigen::Isometry3d>& link_poses);

}  // namespace hallux::model
