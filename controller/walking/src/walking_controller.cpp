#include "hallux/controller/walking_controller.hpp"

#include <time.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "hallux/model/standing_pose.hpp"

namespace hallux::controller {
namespace {

using Clock = std::chrono::steady_clock;
double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

model::RobotPose checked_nominal(const model::RobotModel& model, const model::RobotPose* nominal) {
  model::RobotPose pose = nominal ? *nominal : model::solve_standing_pose(model, {}).pose;
  if (pose.q.size() != model.num_joints())
    throw std::invalid_argument("controller: nominal posture has " + std::to_string(pose.q.size()) + " joints, model " +
                                std::to_string(model.num_joints()));
  return pose;
}

}  // namespace

WalkingController::WalkingController(const model::RobotModel& model, const ControllerParameters& parameters,
                                     const model::RobotPose* nominal)
    : model_(model),
      parameters_(parameters),
      nominal_(checked_nominal(model_, nominal)),
      dyn_(model_, parameters_.gravity),
      core_(model_, parameters_.core),
      walking_(model_, parameters_, nominal_, dyn_.mass()),
      fallback_(model_, nominal_, parameters_.gravity, parameters_.fallback) {}

const ControllerOutput& WalkingController::update(const RobotStateInput& state) {
  const double cpu0 = thread_cpu_us();
  const auto t0 = Clock::now();
  dyn_.set_state(state.base, state.base_omega, state.base_velocity, state.q, state.qd);
  const auto t1 = Clock::now();
  walking_.update(state, dyn_, command_);
  const auto t2 = Clock::now();
  out_.qp_ok = core_.solve(dyn_, command_, whole_body_, diagnostics_);
  out_.status = whole_body_.status;
  if (out_.qp_ok && !within_effort(whole_body_.tau)) {
    out_.qp_ok = false;
    out_.status = "over effort";
  }
  if (out_.qp_ok) {
    out_.tau = whole_body_.tau;
    out_.q_des = state.q;
    out_.kp = Eigen::VectorXd::Zero(model_.num_joints());
    out_.kd = Eigen::VectorXd::Zero(model_.num_joints());
  } else {
    fallback_.command(out_.tau, out_.q_des, out_.kp, out_.kd);
    whole_body_.vdot = Eigen::VectorXd::Zero(dyn_.nv());
    whole_body_.rho = Eigen::VectorXd::Zero(core_.contacts().num_rho());
  }
  out_.dynamics_us = micros(t0, t1);
  out_.walking_us = micros(t1, t2);
  out_.total_us = micros(t0, Clock::now());
  out_.total_cpu_us = thread_cpu_us() - cpu0;
  return out_;
}

// Whether every actuated joint's torque stays within max_effort_ratio of its
// URDF effort limit (passive joints have none).
bool WalkingController::within_effort(const Eigen::VectorXd& tau) const {
  for (int j = 0; j < model_.num_joints(); ++j) {
    const double effort = model_.joints[j].effort;
    if (effort > 0.0 && !(std::abs(tau[j]) <= parameters_.max_effort_ratio * effort)) return false;
  }
  return true;
}

}  // namespace hallux::controller
