#pragma once
// Validation of JOINT_COMMAND messages before anything reaches the integrator.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hallux/joint_command_t.hpp"
#include "hallux/model/robot_model.hpp"

namespace hallux::plant {

// Joint gains a command may carry.  The controller's and hallux-hold's are
// at most 3000 N m/rad and 5 N m s/rad; far larger ones are garbage (under
// the 1 ms zero-order hold a kd above ~0.5 M_ii/dt already diverges).
constexpr double kMaxKp = 1e5;  // N m/rad
constexpr double kMaxKd = 1e3;  // N m s/rad

// How much torque a joint gets, against the URDF's effort limits.  The paper's
// walk on the Atlas v3 model asks up to 1.95 times them (hip pitch; knee 1.4,
// hip roll 1.5, ankle roll 1.6), so the plant applies up to
// effort_scale times the limit and clamps beyond it; every joint-tick above
// the limit itself is counted and reported at the end of the run.
struct TorqueLimits {
  double effort_scale = 3.0;  // > 0; 1 = the URDF's limits exactly
};

struct TorqueCounts {
  long long over_limit = 0;  // joint-ticks with |tau| above the URDF effort
  long long clamped = 0;     // joint-ticks clamped to effort_scale x effort
  double peak_ratio = 0.0;   // largest |tau| / effort asked for
  std::string peak_joint;
};

// Checks a command against the model and, when valid, turns it into one
// torque per model joint: tau + kp (q_des - q) + kd (qd_des - qd), clamped
// to the effort bound (joints without an effort limit in the URDF are not).
class CommandChecker {
 public:
  explicit CommandChecker(const model::RobotModel& model, const TorqueLimits& limits = {});

  // Returns an empty string when `cmd` is valid, else one sentence naming
  // what is wrong and how to fix it.
  std::string check(const joint_command_t& cmd) const;
  // `cmd` must have passed check().  Counts into `counts` when given.
  Eigen::VectorXd torques(const joint_command_t& cmd, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          TorqueCounts* counts = nullptr) const;

  const std::vector<std::string>& actuated_names() const { return actuated_names_; }
  const TorqueLimits& limits() const { return limits_; }

 private:
  const model::RobotModel& model_;
  TorqueLimits limits_;
  std::vector<std::string> actuated_names_;
};

}  // namespace hallux::plant
