#pragma once
// Shared set-up for the plant tests: the committed models and a joint-space
// PD hold around the standing posture.

#include <string>

#include "hallux/model/standing_pose.hpp"
#include "hallux/model/static_torques.hpp"
#include "hallux/plant/plant.hpp"

namespace hallux::test {

inline std::string model_path(const std::string& file) {
  return std::string(HALLUX_SOURCE_DIR) + "/plant/models/" + file;
}

// PD gains that hold Atlas standing under a 1 ms zero-order hold.  The hold
// costs about kp*dt/2 of damping, and kd must stay below ~0.5*M_jj/dt for the
// lightest joints (ankle roll M_jj ~ 0.011, wrists ~ 0.003 kg m^2), so kp is
// kept where kd can still beat the lag.
struct HoldGains {
  double kp_leg = 3000.0, kd_leg = 5.0;  // legs and back
  double kp_arm = 300.0, kd_arm = 0.5;   // arms and neck
};

// PD around q_ref plus `feed_forward` (e.g. model::static_standing_torques).
inline Eigen::VectorXd hold_torques(const plant::Plant& plant, const Eigen::VectorXd& q_ref,
                                    const Eigen::VectorXd& feed_forward, const HoldGains& g = {}) {
  const auto& model = plant.model();
  const Eigen::VectorXd q = plant.pose().q, qd = plant.joint_velocities();
  Eigen::VectorXd tau = feed_forward;
  for (int j = 0; j < model.num_joints(); ++j) {
    if (model.joints[j].is_toe) continue;
    const std::string& n = model.joints[j].name;
    const bool stiff = n.find("leg") != std::string::npos || n.find("back") != std::string::npos;
    const double kp = stiff ? g.kp_leg : g.kp_arm, kd = stiff ? g.kd_leg : g.kd_arm;
    tau[j] += kp * (q_ref[j] - q[j]) - kd * qd[j];
  }
  return tau;
}

}  // namespace hallux::test
