#pragma once
// What the controller commands when the QP fails: a joint PD hold of the
// nominal posture plus the static torques that hold it standing.

#include <Eigen/Core>

#include "hallux/controller/controller_parameters.hpp"
#include "hallux/model/robot_model.hpp"
#include "hallux/model/robot_pose.hpp"

namespace hallux::controller {

class FallbackHold {
 public:
  FallbackHold(const model::RobotModel& model, const model::RobotPose& nominal, double gravity,
               const FallbackGains& gains);
  // Joint command, model joint order.
  void command(Eigen::VectorXd& tau, Eigen::VectorXd& q_des, Eigen::VectorXd& kp, Eigen::VectorXd& kd) const;

 private:
  Eigen::VectorXd static_torques_, q_, kp_, kd_;
};

}  // namespace hallux::controller
