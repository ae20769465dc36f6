#pragma once
// Inverse kinematics of a standing posture (NLopt SLSQP): both soles flat on
// z = 0 at a given stance width, the root upright at a given height, the CoM
// over the centre of the support polygon, joint limits respected.  The plant
// starts from it and the controller uses it as its nominal posture.

#include <map>
#include <string>

#include "hallux/model/robot_model.hpp"
#include "hallux/model/robot_pose.hpp"

namespace hallux::model {

struct StandingPoseOptions {
  double stance_width = 0.20;  // m, between the sole centres (wider splays the legs and the PD hold creeps sideways)
  double root_height = 0.88;   // m, pelvis origin above the ground
  double tolerance = 1e-9;     // on the constraint residuals (m, rad)
  // Angles for joints outside the legs (upper body); unnamed ones stay at 0.
  std::map<std::string, double> upper_body = {{"l_arm_shx", -1.3}, {"r_arm_shx", 1.3}, {"l_arm_ely", 1.8},
                                              {"r_arm_ely", 1.8},  {"l_arm_elx", 0.5}, {"r_arm_elx", -0.5}};
};

struct StandingPoseResult {
  RobotPose pose;
  double foot_error = 0.0;  // worst sole position (m) / orientation (rad) residual
  double com_error = 0.0;   // m, CoM ground projection to the support centre
  int evaluations = 0;
};

// Throws ModelError when no posture satisfies the constraints (e.g. a root
// height the legs cannot reach), naming the option to change.
StandingPoseResult solve_standing_pose(const RobotModel& model, const StandingPoseOptions& options);

// Sole centre of a foot (mean of its flat-sole contact points, toe included),
// in the foot link's frame with the toe at 0.
Eigen::Vector3d sole_centre_in_foot(const RobotModel& model, int side);

}  // namespace hallux::model
