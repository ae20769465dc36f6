#pragma once
// Joint torques that hold a posture still when the weight rests on the soles:
// gravity of each joint's subtree minus the ground forces under that subtree.
// A feed-forward for joint-space holds (no dynamics, no contact solver).

#include <Eigen/Core>

#include "hallux/model/robot_model.hpp"
#include "hallux/model/robot_pose.hpp"

namespace hallux::model {

// The weight m*g is shared between the two sole centres so that the CoM is
// balanced (the CoM must lie between them, as the standing IK makes it).
Eigen::VectorXd static_standing_torques(const RobotModel& model, const RobotPose& pose, double gravity);

}  // namespace hallux::model
