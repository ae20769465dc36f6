#include "hallux/controller/walking_command.hpp"

#include <cmath>

#include "hallux/model/standing_pose.hpp"
#include "hallux/walking_plan_t.hpp"

namespace hallux::controller {
namespace {
bool finite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}
}  // namespace

WalkingPlanDecoder::WalkingPlanDecoder(const model::RobotModel& model) {
  for (int s = 0; s < 2; ++s) sole_in_foot_[s] = model::sole_centre_in_foot(model, s);
}

bool WalkingPlanDecoder::decode(const walking_plan_t& m, WalkingCommand& out, std::string& error) const {
  const std::string which = "WALKING_PLAN tick " + std::to_string(m.tick) + ": ";
  if (!finite(m.icp_des, 2) || !finite(m.icp_vel_des, 2) || !std::isfinite(m.com_height_des) ||
      !finite(m.swing_position, 3) || !finite(m.swing_velocity, 3) || !finite(m.swing_acceleration, 3) ||
      !finite(m.swing_orientation, 4) || !std::isfinite(m.swing_phase)) {
    error = which + "NaN or infinite values";
    return false;
  }
  if (m.support < 0 || m.support > 3) {
    error = which + "support " + std::to_string(m.support) + " (0 double, 1 left, 2 right, 3 standing)";
    return false;
  }
  if (m.unloading_side < -1 || m.unloading_side > 1 || !std::isfinite(m.transfer_phase)) {
    error = which + "unloading_side " + std::to_string(m.unloading_side) + " / transfer_phase " +
            std::to_string(m.transfer_phase) + " (-1 none, 0 left, 1 right; a finite phase)";
    return false;
  }
  if (m.swing_side < -1 || m.swing_side > 1) {
    error = which + "swing_side " + std::to_string(m.swing_side) + " (-1 none, 0 left, 1 right)";
    return false;
  }
  out.tick = m.tick;
  out.icp.icp = Eigen::Vector2d(m.icp_des[0], m.icp_des[1]);
  out.icp.icp_velocity = Eigen::Vector2d(m.icp_vel_des[0], m.icp_vel_des[1]);
  out.icp.com_height = m.com_height_des;
  out.support = static_cast<PlanSupport>(m.support);
  out.swing_side = m.swing_side;
  out.swing_phase = m.swing_phase;
  out.transfer_phase = m.transfer_phase;
  out.unloading_side = m.unloading_side;
  out.toe_off[0] = m.toe_off[0];
  out.toe_off[1] = m.toe_off[1];
  // The preview starts at the current step (the one swinging, or the next).
  out.swing_time = m.num_footsteps > 0 && !m.footsteps.empty() ? m.footsteps[0].swing_time : 0.0;
  if (out.swing_side >= 0) {
    Eigen::Quaterniond q(m.swing_orientation[0], m.swing_orientation[1], m.swing_orientation[2],
                         m.swing_orientation[3]);
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      error = which + "swing_orientation is not a unit quaternion";
      return false;
    }
    const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
    // Sole frame -> foot link origin: the sole centre sits at `offset` in the foot frame.
    const Eigen::Vector3d offset = R * sole_in_foot_[out.swing_side];
    out.swing.pose.linear() = R;
    out.swing.pose.translation() =
        Eigen::Vector3d(m.swing_position[0], m.swing_position[1], m.swing_position[2]) - offset;
    // The swing keeps the yaw of its target: no angular velocity to carry over.
    out.swing.velocity = Eigen::Vector3d(m.swing_velocity[0], m.swing_velocity[1], m.swing_velocity[2]);
    out.swing.acceleration = Eigen::Vector3d(m.swing_acceleration[0], m.swing_acceleration[1], m.swing_acceleration[2]);
  }
  error.clear();
  return true;
}

}  // namespace hallux::controller
