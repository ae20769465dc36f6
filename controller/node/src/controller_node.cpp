#include "hallux/controller/controller_node.hpp"

#include <cmath>
#include <cstdio>

#include "hallux/joint_command_t.hpp"
#include "hallux/make_status.hpp"

namespace hallux::controller {

ControllerNode::ControllerNode(lcm::LCM& lcm, WalkingController& controller, const ControllerNodeOptions& options)
    : lcm_(lcm), controller_(controller), options_(options), decoder_(controller.model()), plan_decoder_(controller.model()) {
  state_sub_ = lcm_.subscribe(options_.state_channel, &ControllerNode::on_state, this);
  plan_sub_ = lcm_.subscribe(options_.plan_channel, &ControllerNode::on_plan, this);
  status_sub_ = lcm_.subscribe(options_.status_channel, &ControllerNode::on_status, this);
}

ControllerNode::~ControllerNode() {
  lcm_.unsubscribe(state_sub_);
  lcm_.unsubscribe(plan_sub_);
  lcm_.unsubscribe(status_sub_);
}

void ControllerNode::publish_status(int64_t tick, int64_t utime, int8_t level, const std::string& code,
                                    const std::string& message, double solve_us) {
  const status_t s = make_status(tick, utime, "hallux-controller", level, code, message, solve_us);
  lcm_.publish(options_.status_channel, &s);
  if (level >= status_t::WARN) std::fprintf(stderr, "hallux-controller: %s\n", message.c_str());
}

void ControllerNode::on_status(const lcm::ReceiveBuffer*, const std::string&, const status_t* msg) {
  if (msg->process == "hallux-plant" && msg->code == "end") plant_ended_ = true;
}

void ControllerNode::on_plan(const lcm::ReceiveBuffer*, const std::string&, const walking_plan_t* msg) {
  WalkingCommand cmd;
  std::string error;
  if (!plan_decoder_.decode(*msg, cmd, error)) {
    if (error != last_plan_error_)  // once per kind of bad plan, not every tick
      publish_status(msg->tick, msg->utime, status_t::WARN, "bad_plan", error + " (plan ignored)", 0.0);
    last_plan_error_ = error;
    return;
  }
  controller_.set_walking_command(cmd);
}

void ControllerNode::on_state(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* msg) {
  std::string error;
  if (!decoder_.decode(*msg, state_, error)) {
    // No command: the plant reports the silent peer and ends the run cleanly.
    publish_status(msg->tick, msg->utime, status_t::ERROR, "bad_state", error, 0.0);
    return;
  }
  // The plant re-sends a state when a command is late: answer it with the
  // command already computed, so the controller's state (foot modes, knee
  // machine, warm start) advances once per tick however often it is asked.
  if (msg->tick == last_command_.tick && sent_ > 0) {
    lcm_.publish(options_.command_channel, &last_command_);
    return;
  }
  const ControllerOutput& out = controller_.update(state_);
  const WholeBodyDiagnostics& diag = controller_.diagnostics();
  const model::RobotModel& m = controller_.model();
  joint_command_t cmd;
  cmd.tick = msg->tick;
  cmd.utime = msg->utime;
  cmd.source = "hallux-controller";
  for (int j : m.actuated_joints()) {
    cmd.joint_name.push_back(m.joints[j].name);
    cmd.tau.push_back(out.tau[j]);
    cmd.q_des.push_back(out.q_des[j]);
    cmd.qd_des.push_back(0.0);
    cmd.kp.push_back(out.kp[j]);
    cmd.kd.push_back(out.kd[j]);
  }
  cmd.num_joints = static_cast<int32_t>(cmd.joint_name.size());
  const WalkingStatus& walking = controller_.walking();
  for (int s = 0; s < 2; ++s)
    cmd.knee_state[s] = walking.walking ? static_cast<int8_t>(walking.knee_state[s]) : static_cast<int8_t>(-1);
  lcm_.publish(options_.command_channel, &cmd);
  last_command_ = cmd;
  ++sent_;
  if (!out.qp_ok) {
    ++fallbacks_;
    if (last_ok_)
      publish_status(msg->tick, msg->utime, status_t::WARN, "qp_failed",
                     "QP failed (" + out.status + "): joint PD hold of the nominal posture", diag.qp_us);
  } else if (!last_ok_) {
    publish_status(msg->tick, msg->utime, status_t::OK, "qp_recovered", "QP solved again", diag.qp_us);
  } else if (options_.status_every > 0 && msg->tick % options_.status_every == 0) {
    char line[240];
    std::snprintf(line, sizeof line,
                  "tick %.0f us (dynamics %.0f, walking %.0f, kinematics %.0f, QP build %.0f, QP %.0f in %d "
                  "iterations, ID %.0f)",
                  out.total_us, out.dynamics_us, out.walking_us, diag.kinematics_us, diag.qp_build_us, diag.qp_us,
                  diag.qp_iterations, diag.id_us);
    publish_status(msg->tick, msg->utime, status_t::OK, "qp", line, diag.qp_us);
  }
  last_ok_ = out.qp_ok;
  if (observer_) observer_(state_);
}

}  // namespace hallux::controller
