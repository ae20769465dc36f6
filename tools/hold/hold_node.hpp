#pragma once
// A joint-space hold: answers every ROBOT_STATE with a JOINT_COMMAND that
// holds the first posture it saw (PD plus the static standing torques).
// Stands in for the whole-body controller when none runs.  Only the run
// followed is answered (see RunFollower); malformed messages are dropped
// (see Inbox).

#include <lcm/lcm-cpp.hpp>

#include <cstdint>

#include "hallux/inbox.hpp"
#include "hallux/model/robot_model.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/run_follower.hpp"
#include "hallux/status_t.hpp"

namespace hallux::tools {

struct HoldGains {
  // Under a 1 ms zero-order hold the lag costs ~kp*dt/2 of damping and kd must
  // stay below ~0.5*M_jj/dt of the lightest joints (ankle roll ~0.011 kg m^2).
  double kp_leg = 3000.0, kd_leg = 5.0;  // legs and back
  double kp_arm = 300.0, kd_arm = 0.5;   // arms and neck
};

class HoldNode {
 public:
  HoldNode(lcm::LCM& lcm, const model::RobotModel& model, const HoldGains& gains = {},
           const std::string& state_channel = "ROBOT_STATE", const std::string& command_channel = "JOINT_COMMAND",
           int64_t run_id = 0);
  HoldNode(const HoldNode&) = delete;
  HoldNode& operator=(const HoldNode&) = delete;
  long long commands_sent() const { return sent_; }
  // True once hallux-plant has announced the end of its run on STATUS.
  bool plant_ended() const { return run_.plant_ended(); }
  const RunFollower& run() const { return run_; }

 private:
  void on_state(const robot_state_t& msg);
  void warn(const std::string& code, const std::string& text);

  lcm::LCM& lcm_;
  const model::RobotModel& model_;
  HoldGains gains_;
  std::string command_channel_;
  bool have_reference_ = false;
  std::vector<double> q_ref_, feed_forward_;
  long long sent_ = 0;
  RunFollower run_;
  Inbox inbox_;  // last: its handlers use everything above
};

}  // namespace hallux::tools
