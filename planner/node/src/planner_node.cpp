#include "hallux/planner/planner_node.hpp"

#include <cmath>
#include <cstdio>

#include "hallux/make_status.hpp"
#include "hallux/planner/messages.hpp"
#include "hallux/walking_plan_t.hpp"

namespace hallux::planner {

namespace {
constexpr size_t kRecentPlans = 8;  // a re-sent state names a plan at most one tick old
}  // namespace

PlannerNode::PlannerNode(lcm::LCM& lcm, const model::RobotModel& model, const PlannerNodeOptions& options)
    : lcm_(lcm), model_(model), options_(options), run_(options.run_id), inbox_(lcm, [this](const std::string& text) {
        reject("bad_message", text);
      }) {
  options_.gait.validate();
  run_.on_foreign = [this](int64_t other) {
    const std::string text = warnings_.note("other_run", other_run_text(other, run_.run_id()));
    if (!text.empty()) publish_status(status_t::WARN, "other_run", text);
  };
  inbox_.subscribe<robot_state_t>(
      options_.state_channel, [this](const robot_state_t& m) { on_state(m); },
      [this](int64_t id) { return run_.accept_state(id); });
  inbox_.subscribe<footstep_plan_t>(
      options_.footstep_channel, [this](const footstep_plan_t& m) { on_footsteps(m); },
      [this](int64_t id) { return run_.accept(id, true); });
  inbox_.subscribe<status_t>(
      options_.status_channel, [this](const status_t& m) { run_.on_status(m); },
      [this](int64_t id) { return run_.accept(id); });
}

void PlannerNode::publish_status(int8_t level, const std::string& code, const std::string& message) {
  const status_t s = make_status(run_.run_id(), last_tick_, last_utime_, "hallux-planner", level, code, message);
  lcm_.publish(options_.status_channel, &s);
  if (level >= status_t::WARN && !options_.quiet) std::fprintf(stderr, "hallux-planner: %s\n", message.c_str());
}

// Bad input, counted; reported at most once a second per kind.
void PlannerNode::reject(const std::string& code, const std::string& message) {
  ++rejected_;
  const std::string text = warnings_.note_kind(code, message);
  if (!text.empty()) publish_status(status_t::ERROR, code, text);
}

void PlannerNode::start(const robot_state_t& msg) {
  const std::vector<Foothold> feet = footholds_from_pose(model_, pose_from_state(msg, model_));
  // omega from the CoM's height above the ground the robot stands on.
  const double ground = options_.terrain.flat() ? 0.0 : options_.terrain.height(msg.com[0], msg.com[1]);
  const PlannerSetup setup = make_setup(model_, options_.gait, msg.com[2] - ground, options_.terrain);
  // The ICP of the first state: CoM plus its velocity over omega.
  const Eigen::Vector2d xi(msg.com[0] + msg.com_velocity[0] / setup.omega,
                           msg.com[1] + msg.com_velocity[1] / setup.omega);
  plan_ = std::make_unique<WalkingPlan>(setup, feet, xi);
  const double t0 = msg.utime * 1e-6 + options_.gait.start_delay;
  const std::string reach = pending_ ? check_reach(*pending_, feet) : "";
  if (!reach.empty()) {
    reject("bad_footsteps", reach + " (plan ignored: walking the default footsteps)");
    pending_.reset();
  }
  if (pending_) {
    std::vector<Footstep> steps;
    for (const footstep_t& s : pending_->steps) steps.push_back(from_message(s));
    plan_->start(t0, steps);
    pending_.reset();
  } else {
    const Foothold initial[2] = {feet[0], feet[1]};
    plan_->start(t0, make_footsteps(initial, options_.gait));
  }
  plan_start_ = plan_->start_time();
  report_terrain_notes();
}

void PlannerNode::report_terrain_notes() {
  const std::vector<std::string>& notes = plan_->terrain_notes();
  for (; notes_reported_ < notes.size(); ++notes_reported_)
    publish_status(status_t::WARN, "terrain", notes[notes_reported_]);
}

void PlannerNode::watch_icp(const robot_state_t& msg, double t) {
  const double omega = plan_->setup().omega;
  const Eigen::Vector2d xi(msg.com[0] + msg.com_velocity[0] / omega, msg.com[1] + msg.com_velocity[1] / omega);
  const std::optional<StepAdjustment> a = plan_->adjust_to_icp(t, xi);
  if (!a) return;
  adjustments_.push_back(*a);
  char line[200];
  std::snprintf(line, sizeof line,
                "t=%.3f s: ICP %.3f m off the reference (%+.3f, %+.3f): step %d moved by (%+.3f, %+.3f) m, "
                "%.3f m in all",
                t, a->icp_error.norm(), a->icp_error.x(), a->icp_error.y(), a->step, a->shift.x(), a->shift.y(),
                a->total.norm());
  publish_status(status_t::OK, "step_adjusted", line);
  report_terrain_notes();
}

void PlannerNode::watch_touchdown(const robot_state_t& msg, double t) {
  if (plan_->start_time() != plan_start_) {  // a new walk: its steps count from 0
    plan_start_ = plan_->start_time();
    touchdowns_ = 0;
  }
  const PlanSample s = plan_->sample(t);
  if (!s.phase) return;
  if (s.phase->type == PhaseType::Swing) {
    if (!msg.foot_contact[s.swing_side]) lifted_[s.swing_side] = true;
    return;
  }
  // In the transfer after step k-1: has that foot come down?
  const int k = s.step;
  if (k < 1 || touchdowns_ >= k) return;
  const int landed = k - 1, side = plan_->steps()[landed].foothold.side;
  // Only a foot that was seen in the air has a new foothold (under a joint
  // hold nothing moves, and the old foothold is no measurement of the step).
  if (!lifted_[side]) {
    touchdowns_ = k;
    return;
  }
  if (!msg.foot_contact[side]) return;
  touchdowns_ = k;
  lifted_[side] = false;
  if (!options_.gait.replan_at_touchdown) return;
  const Foothold measured = footholds_from_pose(model_, pose_from_state(msg, model_))[side];
  const Foothold& planned = plan_->steps()[landed].foothold;
  if ((measured.xy() - planned.xy()).norm() < 1e-4 && std::abs(measured.yaw - planned.yaw) < 1e-3) return;
  plan_->touchdown(landed, measured, t);
  ++replans_;
  report_terrain_notes();
}

const walking_plan_t* PlannerNode::sent_plan(int64_t tick) const {
  for (const walking_plan_t& p : recent_)
    if (p.tick == tick) return &p;
  return nullptr;
}

void PlannerNode::resend(int64_t tick) {
  if (const walking_plan_t* p = sent_plan(tick)) {
    lcm_.publish(options_.plan_channel, p);
    ++resent_;
  }
}

void PlannerNode::on_state(const robot_state_t& msg) {
  const std::string error = check_state(msg, model_);
  if (!error.empty()) {
    reject("bad_state", error + " (no plan for this tick)");
    return;
  }
  run_.heard_tick(msg.tick);
  const double t = msg.utime * 1e-6;
  const bool fresh = msg.tick > last_tick_;  // the plant re-sends a state when a command or a plan is late
  if (!fresh) {
    // Seen again: whoever missed a plan gets it again, the one the state
    // names (the controller's) first, then this tick's (the plant's).
    if (msg.plan_tick >= 0 && msg.plan_tick != msg.tick) resend(msg.plan_tick);
    if (sent_plan(msg.tick)) {
      resend(msg.tick);
      return;
    }
  } else {
    last_tick_ = msg.tick;
    last_utime_ = msg.utime;
    try {
      if (!plan_) {
        start(msg);
      } else {
        watch_touchdown(msg, t);
        if (options_.gait.step_adjust) watch_icp(msg, t);
      }
    } catch (const std::exception& e) {
      reject("plan_failed", e.what());
      return;
    }
  }
  if (!plan_) return;
  walking_plan_t out = to_message(*plan_, plan_->sample(t), msg.tick, msg.utime, options_.gait.preview_steps);
  out.run_id = run_.run_id();
  lcm_.publish(options_.plan_channel, &out);
  ++sent_;
  recent_.push_back(std::move(out));
  if (recent_.size() > kRecentPlans) recent_.pop_front();
}

void PlannerNode::on_footsteps(const footstep_plan_t& msg) {
  std::string error = check_footstep_plan(msg);
  if (error.empty() && plan_) {
    // The first step lands near where the feet stand (replacing) or the last queued step (appending).
    const double now = last_utime_ * 1e-6;
    const PlanSample s = plan_->sample(now);
    const std::vector<Foothold> stand = {s.feet[0], s.feet[1]};
    error = check_reach(msg, msg.replace ? stand : plan_->feet_before(static_cast<int>(plan_->steps().size())));
  }
  if (!error.empty()) {
    reject("bad_footsteps", error + " (plan ignored)");
    return;
  }
  if (!plan_) {
    pending_ = msg;
    return;
  }
  std::vector<Footstep> steps;
  for (const footstep_t& s : msg.steps) steps.push_back(from_message(s));
  plan_->set_steps(last_utime_ * 1e-6, steps, msg.replace);
  publish_status(status_t::OK, "footsteps",
                 "accepted " + std::to_string(steps.size()) + " footsteps (" +
                     (msg.replace ? "replacing" : "appended to") + " the queue)");
}

}  // namespace hallux::planner
