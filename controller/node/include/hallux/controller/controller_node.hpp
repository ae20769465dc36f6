#pragma once
// hallux-controller's loop on an LCM bus: every ROBOT_STATE(k) is answered
// with JOINT_COMMAND(k) from the whole-body QP (or its PD fallback); the
// newest WALKING_PLAN, when one arrives, gives the ICP reference.  STATUS
// carries the QP solve time every `status_every` ticks and any fallback at
// once.  Works on any provider (udpm between processes, memq:// in one).

#include <lcm/lcm-cpp.hpp>

#include <functional>
#include <string>
#include <utility>

#include "hallux/controller/walking_controller.hpp"
#include "hallux/joint_command_t.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/status_t.hpp"
#include "hallux/walking_plan_t.hpp"

namespace hallux::controller {

struct ControllerNodeOptions {
  std::string state_channel = "ROBOT_STATE";
  std::string plan_channel = "WALKING_PLAN";
  std::string command_channel = "JOINT_COMMAND";
  std::string status_channel = "STATUS";
  int status_every = 100;  // ticks between routine STATUS messages
};

class ControllerNode {
 public:
  ControllerNode(lcm::LCM& lcm, WalkingController& controller, const ControllerNodeOptions& options = {});
  ~ControllerNode();

  long long commands_sent() const { return sent_; }
  long long fallbacks() const { return fallbacks_; }
  bool plant_ended() const { return plant_ended_; }
  const WalkingController& controller() const { return controller_; }
  const RobotStateInput& last_state() const { return state_; }
  // Called after each freshly computed command has been published (not for
  // the repeats that answer a re-sent state).
  void set_observer(std::function<void(const RobotStateInput&)> observer) { observer_ = std::move(observer); }

 private:
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* msg);
  void on_plan(const lcm::ReceiveBuffer*, const std::string&, const walking_plan_t* msg);
  void on_status(const lcm::ReceiveBuffer*, const std::string&, const status_t* msg);
  void publish_status(int64_t tick, int64_t utime, int8_t level, const std::string& code, const std::string& message,
                      double solve_us);

  lcm::LCM& lcm_;
  WalkingController& controller_;
  ControllerNodeOptions options_;
  StateDecoder decoder_;
  WalkingPlanDecoder plan_decoder_;
  joint_command_t last_command_;  // answer to a re-sent state
  std::string last_plan_error_;
  RobotStateInput state_;
  lcm::Subscription* state_sub_ = nullptr;
  lcm::Subscription* plan_sub_ = nullptr;
  lcm::Subscription* status_sub_ = nullptr;
  long long sent_ = 0, fallbacks_ = 0;
  bool plant_ended_ = false;
  bool last_ok_ = true;
  std::function<void(const RobotStateInput&)> observer_;
};

}  // namespace hallux::controller
