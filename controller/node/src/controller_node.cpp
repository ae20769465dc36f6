#include "hallux/controller/controller_node.hpp"

#include <cmath>
#include <cstdio>

#include "hallux/joint_command_t.hpp"
#include "hallux/make_status.hpp"

namespace hallux::controller {
namespace {
constexpr int64_t kKeptPlans = 64;
}  // namespace

ControllerNode::ControllerNode(lcm::LCM& lcm, WalkingController& controller, const ControllerNodeOptions& options)
    : lcm_(lcm),
      controller_(controller),
      options_(options),
      decoder_(controller.model()),
      plan_decoder_(controller.model()),
      actuated_(controller.model().actuated_joints()),
      run_(options.run_id),
      inbox_(lcm, [this](const std::string& text) { warn(last_state_tick_, 0, "bad_message", text); }) {
  run_.on_foreign = [this](int64_t other) {
    warn(last_state_tick_, 0, "other_run", other_run_text(other, run_.run_id()));
  };
  inbox_.subscribe<robot_state_t>(
      options_.state_channel, [this](const robot_state_t& m) { on_state(m); },
      [this](int64_t id) { return run_.accept_state(id); });
  inbox_.subscribe<walking_plan_t>(
      options_.plan_channel, [this](const walking_plan_t& m) { on_plan(m); },
      [this](int64_t id) { return run_.accept(id); });
  inbox_.subscribe<status_t>(
      options_.status_channel, [this](const status_t& m) { run_.on_status(m); },
      [this](int64_t id) { return run_.accept(id); });
}

void ControllerNode::publish_status(int64_t tick, int64_t utime, int8_t level, const std::string& code,
                                    const std::string& message, double solve_us) {
  const status_t s = make_status(run_.run_id(), tick, utime, "hallux-controller", level, code, message, solve_us);
  lcm_.publish(options_.status_channel, &s);
  if (level >= status_t::WARN && !options_.quiet) std::fprintf(stderr, "hallux-controller: %s\n", message.c_str());
}

// Warnings that can repeat every tick go out at most once a second per code.
void ControllerNode::warn(int64_t tick, int64_t utime, const std::string& code, const std::string& message) {
  const std::string text = warnings_.note_kind(code, message);
  if (!text.empty()) publish_status(tick, utime, status_t::WARN, code, text, 0.0);
}

void ControllerNode::on_plan(const walking_plan_t& msg) {
  WalkingCommand cmd;
  std::string error;
  if (!plan_decoder_.decode(msg, cmd, error)) {
    warn(msg.tick, msg.utime, "bad_plan", error + " (plan ignored)");
    return;
  }
  if (!msg.footsteps.empty() && !(std::isfinite(cmd.swing_time) && cmd.swing_time > 0.0)) {
    warn(
        msg.tick, msg.utime, "bad_plan",
        "WALKING_PLAN tick " + std::to_string(msg.tick) + ": footstep swing_time is not finite and > 0 (plan ignored)");
    return;
  }
  plans_[msg.tick] = cmd;
  while (!plans_.empty() && plans_.begin()->first < msg.tick - kKeptPlans) plans_.erase(plans_.begin());
  if (waiting_ && waiting_->plan_tick == msg.tick) {
    const Waiting w = *waiting_;
    waiting_.reset();
    answer(w.tick, w.utime, w.state, &plans_.at(msg.tick));
  }
}

void ControllerNode::on_state(const robot_state_t& msg) {
  std::string error;
  if (!decoder_.decode(msg, state_, error)) {
    // No command: the plant reports the silent peer and ends the run cleanly.
    warn(msg.tick, msg.utime, "bad_state", error);
    return;
  }
  run_.heard_tick(msg.tick);
  if (msg.tick < last_state_tick_) {  // the plant was reset to tick 0: the plans kept are of the old walk
    plans_.clear();
    waiting_.reset();
    last_command_.tick = -1;
  }
  last_state_tick_ = msg.tick;
  // The plant re-sends a state when a command or a plan is late: answer it
  // with the command already computed, so the controller's state (foot
  // modes, knee machine, warm start) advances once per tick however often
  // it is asked.
  if (msg.tick == last_command_.tick && sent_ > 0) {
    lcm_.publish(options_.command_channel, &last_command_);
    return;
  }
  const WalkingCommand* plan = nullptr;
  if (msg.plan_tick >= 0) {
    const auto it = plans_.find(msg.plan_tick);
    if (it == plans_.end()) {  // lost or late: wait for it (the planner sends it again)
      if (!waiting_ || waiting_->tick != msg.tick) ++waited_;
      waiting_ = Waiting{msg.tick, msg.utime, msg.plan_tick, state_};
      return;
    }
    plan = &it->second;
  } else if (!plans_.empty()) {
    plan = &plans_.rbegin()->second;
  }
  waiting_.reset();
  answer(msg.tick, msg.utime, state_, plan);
}

void ControllerNode::answer(int64_t tick, int64_t utime, const RobotStateInput& state, const WalkingCommand* plan) {
  if (plan) controller_.set_walking_command(*plan);
  const ControllerOutput& out = controller_.update(state);
  const WholeBodyDiagnostics& diag = controller_.diagnostics();
  const model::RobotModel& m = controller_.model();
  // Filled in place: the command is also the answer to a re-sent state, and
  // its names and arrays keep their storage from one tick to the next.
  joint_command_t& cmd = last_command_;
  cmd.run_id = run_.run_id();
  cmd.tick = tick;
  cmd.utime = utime;
  cmd.source = "hallux-controller";
  const std::vector<int>& actuated = actuated_;
  const size_t n = actuated.size();
  for (auto* v : {&cmd.tau, &cmd.q_des, &cmd.qd_des, &cmd.kp, &cmd.kd}) v->resize(n);
  cmd.joint_name.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const int j = actuated[i];
    cmd.joint_name[i] = m.joints[j].name;
    cmd.tau[i] = out.tau[j];
    cmd.q_des[i] = out.q_des[j];
    cmd.qd_des[i] = 0.0;
    cmd.kp[i] = out.kp[j];
    cmd.kd[i] = out.kd[j];
  }
  cmd.num_joints = static_cast<int32_t>(n);
  const WalkingStatus& walking = controller_.walking();
  for (int s = 0; s < 2; ++s)
    cmd.knee_state[s] = walking.walking ? static_cast<int8_t>(walking.knee_state[s]) : static_cast<int8_t>(-1);
  lcm_.publish(options_.command_channel, &cmd);
  ++sent_;
  if (!out.qp_ok) {
    ++fallbacks_;
    if (last_ok_)
      publish_status(tick, utime, status_t::WARN, "qp_failed",
                     "QP failed (" + out.status + "): joint PD hold of the nominal posture", diag.qp_us);
  } else if (!last_ok_) {
    publish_status(tick, utime, status_t::OK, "qp_recovered", "QP solved again", diag.qp_us);
  } else if (options_.status_every > 0 && tick % options_.status_every == 0) {
    char line[240];
    std::snprintf(line, sizeof line,
                  "tick %.0f us (dynamics %.0f, walking %.0f, kinematics %.0f, QP build %.0f, QP %.0f in %d "
                  "iterations, ID %.0f)",
                  out.total_us, out.dynamics_us, out.walking_us, diag.kinematics_us, diag.qp_build_us, diag.qp_us,
                  diag.qp_iterations, diag.id_us);
    publish_status(tick, utime, status_t::OK, "qp", line, diag.qp_us);
  }
  last_ok_ = out.qp_ok;
  if (observer_) observer_(state);
}

}  // namespace hallux::controller
