#include "hallux/plant/command_check.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

namespace hallux::plant {

CommandChecker::CommandChecker(const model::RobotModel& model, const TorqueLimits& limits)
    : model_(model), limits_(limits) {
  if (!(std::isfinite(limits.effort_scale) && limits.effort_scale > 0.0))
    throw std::invalid_argument("effort scale must be finite and > 0 (1 = the URDF's effort limits)");
  for (int j : model.actuated_joints()) actuated_names_.push_back(model.joints[j].name);
}

std::string CommandChecker::check(const joint_command_t& cmd) const {
  const size_t n = actuated_names_.size();
  if (cmd.num_joints != static_cast<int>(n))
    return "JOINT_COMMAND from '" + cmd.source + "' names " + std::to_string(cmd.num_joints) + " joints; the model '" +
           model_.name + "' has " + std::to_string(n) +
           " actuated joints: send one entry per actuated joint (toe springs excluded)";
  std::set<std::string> seen;
  for (int i = 0; i < cmd.num_joints; ++i) {
    const std::string& name = cmd.joint_name[i];
    const int j = model_.find_joint(name);
    if (j < 0)
      return "JOINT_COMMAND from '" + cmd.source + "' names unknown joint '" + name +
             "': use the joint names of ROBOT_STATE";
    if (model_.joints[j].is_toe)
      return "JOINT_COMMAND from '" + cmd.source + "' drives toe joint '" + name +
             "', which is a passive spring: leave it out";
    if (!seen.insert(name).second) return "JOINT_COMMAND from '" + cmd.source + "' names joint '" + name + "' twice";
    const double values[5] = {cmd.tau[i], cmd.q_des[i], cmd.qd_des[i], cmd.kp[i], cmd.kd[i]};
    const char* fields[5] = {"tau", "q_des", "qd_des", "kp", "kd"};
    for (int k = 0; k < 5; ++k)
      if (!std::isfinite(values[k]))
        return "JOINT_COMMAND from '" + cmd.source + "' has " + fields[k] + " = " + std::to_string(values[k]) +
               " for joint '" + name + "': every value must be finite (check the controller's QP status)";
    if (cmd.kp[i] < 0 || cmd.kd[i] < 0)
      return "JOINT_COMMAND from '" + cmd.source + "' has a negative gain for joint '" + name + "'";
    if (cmd.kp[i] > kMaxKp || cmd.kd[i] > kMaxKd)
      return "JOINT_COMMAND from '" + cmd.source + "' has kp = " + std::to_string(cmd.kp[i]) +
             ", kd = " + std::to_string(cmd.kd[i]) + " for joint '" + name + "': gains must stay within " +
             std::to_string(static_cast<int>(kMaxKp)) + " N m/rad and " + std::to_string(static_cast<int>(kMaxKd)) +
             " N m s/rad";
  }
  return {};
}

Eigen::VectorXd CommandChecker::torques(const joint_command_t& cmd, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                        TorqueCounts* counts) const {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(model_.num_joints());
  for (int i = 0; i < cmd.num_joints; ++i) {
    const int j = model_.find_joint(cmd.joint_name[i]);
    double t = cmd.tau[i] + cmd.kp[i] * (cmd.q_des[i] - q[j]) + cmd.kd[i] * (cmd.qd_des[i] - qd[j]);
    const double effort = model_.joints[j].effort;
    if (effort > 0.0) {
      const double ratio = std::abs(t) / effort, bound = limits_.effort_scale * effort;
      if (counts) {
        if (ratio > 1.0) ++counts->over_limit;
        if (ratio > counts->peak_ratio) {
          counts->peak_ratio = ratio;
          counts->peak_joint = cmd.joint_name[i];
        }
      }
      if (std::abs(t) > bound) {
        t = std::copysign(bound, t);
        if (counts) ++counts->clamped;
      }
    }
    tau[j] = t;
  }
  return tau;
}

}  // namespace hallux::plant
