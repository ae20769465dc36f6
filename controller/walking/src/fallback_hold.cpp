#include "hallux/controller/fallback_hold.hpp"

#include <string>

#include "hallux/model/static_torques.hpp"

namespace hallux::controller {
namespace {
// Legs and back carry the weight; arms and neck only themselves.
bool is_stiff_joint(const std::string& name) {
  return name.find("leg") != std::string::npos || name.find("back") != std::string::npos;
}
}  // namespace

FallbackHold::FallbackHold(const model::RobotModel& model, const model::RobotPose& nominal, double gravity,
                           const FallbackGains& gains)
    : static_torques_(model::static_standing_torques(model, nominal, gravity)), q_(nominal.q) {
  const int nj = model.num_joints();
  kp_.resize(nj);
  kd_.resize(nj);
  for (int j = 0; j < nj; ++j) {
    const bool stiff = is_stiff_joint(model.joints[j].name);
    kp_[j] = stiff ? gains.kp_leg : gains.kp_arm;
    kd_[j] = stiff ? gains.kd_leg : gains.kd_arm;
  }
}

void FallbackHold::command(Eigen::VectorXd& tau, Eigen::VectorXd& q_des, Eigen::VectorXd& kp,
                           Eigen::VectorXd& kd) const {
  tau = static_torques_;
  q_des = q_;
  kp = kp_;
  kd = kd_;
}

}  // namespace hallux::controller
