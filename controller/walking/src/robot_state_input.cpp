#include "hallux/controller/robot_state_input.hpp"

#include <cmath>

#include "hallux/robot_state_t.hpp"

namespace hallux::controller {

bool StateDecoder::decode(const robot_state_t& msg, RobotStateInput& out, std::string& error) {
  const int n = model_.num_joints();
  if (msg.num_joints != static_cast<int>(msg.joint_name.size()) || msg.q.size() != msg.joint_name.size() ||
      msg.qd.size() != msg.joint_name.size()) {
    error = "ROBOT_STATE arrays disagree with num_joints=" + std::to_string(msg.num_joints);
    return false;
  }
  if (msg.joint_name != names_) {
    std::vector<int> map(msg.joint_name.size(), -1);
    std::vector<char> seen(n, 0);
    for (size_t i = 0; i < msg.joint_name.size(); ++i) {
      const int j = model_.find_joint(msg.joint_name[i]);
      if (j < 0) {
        error = "ROBOT_STATE names joint '" + msg.joint_name[i] + "' that model " + model_.name +
                " does not have (does --model match the plant's?)";
        return false;
      }
      map[i] = j;
      seen[j] = 1;
    }
    for (int j = 0; j < n; ++j)
      if (!seen[j]) {
        error = "ROBOT_STATE lacks joint '" + model_.joints[j].name + "' (does --model match the plant's?)";
        return false;
      }
    names_ = msg.joint_name;
    map_ = map;
  }
  if (!(msg.tick_period > 0.0) || !std::isfinite(msg.tick_period) || !std::isfinite(msg.toe_stiffness) ||
      !std::isfinite(msg.toe_damping) || msg.toe_stiffness < 0.0 || msg.toe_damping < 0.0) {
    error = "ROBOT_STATE tick " + std::to_string(msg.tick) + ": tick_period " + std::to_string(msg.tick_period) +
            " s, toe spring " + std::to_string(msg.toe_stiffness) + " N m/rad, " + std::to_string(msg.toe_damping) +
            " N m s/rad (expected a positive period and non-negative finite spring values)";
    return false;
  }
  out.tick = msg.tick;
  out.tick_period = msg.tick_period;
  out.time = static_cast<double>(msg.tick) * msg.tick_period;
  out.toe_stiffness = msg.toe_stiffness;
  out.toe_damping = msg.toe_damping;
  out.q.resize(n);
  out.qd.resize(n);
  for (size_t i = 0; i < map_.size(); ++i) {
    out.q[map_[i]] = msg.q[i];
    out.qd[map_[i]] = msg.qd[i];
  }
  const Eigen::Quaterniond qb(msg.base_orientation[0], msg.base_orientation[1], msg.base_orientation[2],
                              msg.base_orientation[3]);
  out.base.linear() = qb.normalized().toRotationMatrix();
  for (int k = 0; k < 3; ++k) {
    out.base.translation()[k] = msg.base_position[k];
    out.base_omega[k] = msg.base_angular_velocity[k];
    out.base_velocity[k] = msg.base_linear_velocity[k];
  }
  for (int s = 0; s < 2; ++s) {
    out.foot_contact[s] = msg.foot_contact[s];
    out.toe_contact[s] = msg.toe_contact[s];
    for (int k = 0; k < 6; ++k) {
      out.foot_wrench[s][k] = msg.foot_wrench[s][k];
      out.toe_wrench[s][k] = msg.toe_wrench[s][k];
    }
  }
  if (!out.q.allFinite() || !out.qd.allFinite() || !out.base.matrix().allFinite() || !out.base_omega.allFinite() ||
      !out.base_velocity.allFinite() || !out.foot_wrench[0].allFinite() || !out.foot_wrench[1].allFinite() ||
      !out.toe_wrench[0].allFinite() || !out.toe_wrench[1].allFinite()) {
    error = "ROBOT_STATE has non-finite values (tick " + std::to_string(msg.tick) + ")";
    return false;
  }
  return true;
}

bool measured_cmp(const RobotStateInput& state, const Eigen::Vector3d& com, double min_fz, Eigen::Vector2d& cmp) {
  const Eigen::Vector3d f = state.foot_wrench[0].head<3>() + state.foot_wrench[1].head<3>();
  if (!(f.z() > min_fz)) return false;
  // r_cmp = x_com - f_xy / f_z * z_com
  cmp = com.head<2>() - f.head<2>() / f.z() * com.z();
  return true;
}

}  // namespace hallux::controller
