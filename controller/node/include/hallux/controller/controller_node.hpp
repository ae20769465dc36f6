#pragma once
// hallux-controller's loop on an LCM bus: every ROBOT_STATE(k) is answered
// with JOINT_COMMAND(k) from the whole-body QP (or its PD fallback), with
// the WALKING_PLAN the state names (robot_state_t.plan_tick: in lockstep
// with a planner the plan of tick k-1, which the plant stepped with; else
// the newest).  Plans are kept by tick: a state whose plan has not arrived
// (lost in transit) is not answered until it does, never answered with
// another plan; the plant sends the state again and the planner, seeing it
// again, sends that plan again.  Only the run followed is answered (see
// RunFollower), and malformed messages are dropped with a STATUS warning
// (see Inbox).  STATUS carries the QP solve time every `status_every`
// ticks and any fallback at once.  Works on any provider (udpm between
// processes, memq:// in one).

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hallux/controller/walking_controller.hpp"
#include "hallux/inbox.hpp"
#include "hallux/joint_command_t.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/run_follower.hpp"
#include "hallux/status_t.hpp"
#include "hallux/walking_plan_t.hpp"
#include "hallux/warning_limiter.hpp"

namespace hallux::controller {

struct ControllerNodeOptions {
  std::string state_channel = "ROBOT_STATE";
  std::string plan_channel = "WALKING_PLAN";
  std::string command_channel = "JOINT_COMMAND";
  std::string status_channel = "STATUS";
  int status_every = 100;  // ticks between routine STATUS messages; <= 0 none
  int64_t run_id = 0;      // the run to answer; 0: the first plant heard
  bool quiet = false;      // no stderr lines for warnings
};

class ControllerNode {
 public:
  ControllerNode(lcm::LCM& lcm, WalkingController& controller, const ControllerNodeOptions& options = {});

  long long commands_sent() const { return sent_; }
  long long fallbacks() const { return fallbacks_; }
  // States that had to wait for their plan (it was lost, or late).
  long long plans_waited_for() const { return waited_; }
  long long messages_dropped() const { return inbox_.dropped(); }
  bool plant_ended() const { return run_.plant_ended(); }
  const RunFollower& run() const { return run_; }
  const WalkingController& controller() const { return controller_; }
  const RobotStateInput& last_state() const { return state_; }
  // Called after each freshly computed command has been published (not for
  // the repeats that answer a re-sent state).
  void set_observer(std::function<void(const RobotStateInput&)> observer) { observer_ = std::move(observer); }

 private:
  void on_state(const robot_state_t& msg);
  void on_plan(const walking_plan_t& msg);
  void answer(int64_t tick, int64_t utime, const RobotStateInput& state, const WalkingCommand* plan);
  void publish_status(int64_t tick, int64_t utime, int8_t level, const std::string& code, const std::string& message,
                      double solve_us);
  void warn(int64_t tick, int64_t utime, const std::string& code, const std::string& message);

  lcm::LCM& lcm_;
  WalkingController& controller_;
  ControllerNodeOptions options_;
  StateDecoder decoder_;
  WalkingPlanDecoder plan_decoder_;
  std::vector<int> actuated_;     // the command's joints, model indices
  joint_command_t last_command_;  // answer to a re-sent state
  RobotStateInput state_;
  // Decoded plans by tick: the newest kKeptPlans (a state needs one of the last few).
  std::map<int64_t, WalkingCommand> plans_;
  struct Waiting {
    int64_t tick = 0, utime = 0, plan_tick = -1;
    RobotStateInput state;
  };
  std::optional<Waiting> waiting_;  // a state whose plan has not arrived yet
  int64_t last_state_tick_ = -1;
  long long sent_ = 0, fallbacks_ = 0, waited_ = 0;
  bool last_ok_ = true;
  WarningLimiter warnings_;
  std::function<void(const RobotStateInput&)> observer_;
  RunFollower run_;
  Inbox inbox_;  // last: its handlers use everything above
};

}  // namespace hallux::controller
