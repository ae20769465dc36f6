#include "hallux/planner/planner_node.hpp"

#include <cmath>
#include <cstdio>

#include "hallux/make_status.hpp"
#include "hallux/planner/messages.hpp"
#include "hallux/walking_plan_t.hpp"

namespace hallux::planner {

PlannerNode::PlannerNode(lcm::LCM& lcm, const model::RobotModel& model, const PlannerNodeOptions& options)
    : lcm_(lcm), model_(model), options_(options) {
  options_.gait.validate();
  subs_.push_back(lcm_.subscribe(options_.state_channel, &PlannerNode::on_state, this));
  subs_.push_back(lcm_.subscribe(options_.footstep_channel, &PlannerNode::on_footsteps, this));
  subs_.push_back(lcm_.subscribe(options_.status_channel, &PlannerNode::on_status, this));
}

PlannerNode::~PlannerNode() {
  for (lcm::Subscription* s : subs_) lcm_.unsubscribe(s);
}

void PlannerNode::publish_status(int8_t level, const std::string& code, const std::string& message) {
  const status_t s = make_status(last_tick_, last_utime_, "hallux-planner", level, code, message);
  lcm_.publish(options_.status_channel, &s);
  if (level >= status_t::WARN && !options_.quiet) std::fprintf(stderr, "hallux-planner: %s\n", message.c_str());
}

void PlannerNode::on_status(const lcm::ReceiveBuffer*, const std::string&, const status_t* msg) {
  if (msg->process == "hallux-plant" && msg->code == "end") plant_ended_ = true;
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

void PlannerNode::on_state(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* msg) {
  const std::string error = check_state(*msg, model_);
  if (!error.empty()) {
    ++rejected_;
    publish_status(status_t::ERROR, "bad_state", error + " (no plan for this tick)");
    return;
  }
  const double t = msg->utime * 1e-6;
  const bool fresh = msg->tick > last_tick_;  // the plant re-sends a state when a command is late
  if (fresh) {
    last_tick_ = msg->tick;
    last_utime_ = msg->utime;
    try {
      if (!plan_) {
        start(*msg);
      } else {
        watch_touchdown(*msg, t);
        if (options_.gait.step_adjust) watch_icp(*msg, t);
      }
    } catch (const std::exception& e) {
      ++rejected_;
      publish_status(status_t::ERROR, "plan_failed", e.what());
      return;
    }
  }
  if (!plan_) return;
  const walking_plan_t out =
      to_message(*plan_, plan_->sample(t), msg->tick, msg->utime, options_.gait.preview_steps);
  lcm_.publish(options_.plan_channel, &out);
  ++sent_;
}

void PlannerNode::on_footsteps(const lcm::ReceiveBuffer*, const std::string&, const footstep_plan_t* msg) {
  const std::string error = check_footstep_plan(*msg);
  if (!error.empty()) {
    ++rejected_;
    publish_status(status_t::ERROR, "bad_footsteps", error + " (plan ignored)");
    return;
  }
  if (!plan_) {
    pending_ = *msg;
    return;
  }
  std::vector<Footstep> steps;
  for (const footstep_t& s : msg->steps) steps.push_back(from_message(s));
  plan_->set_steps(last_utime_ * 1e-6, steps, msg->replace);
  publish_status(status_t::OK, "footsteps", "accepted " + std::to_string(steps.size()) + " footsteps (" +
                                                (msg->replace ? "replacing" : "appended to") + " the queue)");
}

}  // namespace hallux::planner
