#pragma once
// Validation of JOINT_COMMAND messages before anything reaches the integrator.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hallux/joint_command_t.hpp"
#include "hallux/model/robot_model.hpp"

namespace hallux::plant {

// Checks a command against the model and, when valid, turns it into one
// torque per model joint: tau + kp (q_des - q) + kd (qd_des - qd).
class CommandChecker {
 public:
  explicit CommandChecker(const model::RobotModel& model);

  // Returns an empty string when `cmd` is valid, else one sentence naming
  // what is wrong and how to fix it.
  std::string check(const joint_command_t& cmd) const;
  // `cmd` must have passed check().
  Eigen::VectorXd torques(const joint_command_t& cmd, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& qd) const;

  const std::vector<std::string>& actuated_names() const { return actuated_names_; }

 private:
  const model::RobotModel& model_;
  std::vector<std::string> actuated_names_;
};

}  // namespace hallux::plant
