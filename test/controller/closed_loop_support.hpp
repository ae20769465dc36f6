#pragma once
// The controller closed around the plant, standing, in hallux-walk's loop
// (plant, planner with a plan of no steps, and controller nodes over
// memq://), with an observer that measures slip, pelvis height, QP residuals,
// the ICP error and the match between commanded and realised accelerations.

#include <cmath>

#include "controller_test_support.hpp"
#include "hallux/walk/walk_runner.hpp"

namespace hallux::test {

struct PushSpec {
  double time = -1.0;                               // s; < 0: none
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N on the pelvis origin
  double duration = 0.1;
};

struct RunResult {
  walk::WalkEnd end = walk::WalkEnd::Error;
  long long ticks = 0;
  long long fallbacks = 0;
  double max_slip = 0.0;      // m, horizontal, either foot, from tick 0
  double pelvis_drift = 0.0;  // m, |z(end) - z(0)|
  double min_pelvis_height = 1e9;
  double max_equality_residual = 0.0;
  double max_id_base_residual = 0.0;
  double accel_rms = 0.0;         // rad/s^2, leg joints, commanded vs realised, after settle
  double accel_signal_rms = 0.0;  // rad/s^2, RMS of the realised leg accelerations there
  double final_icp_error = 0.0;   // m, ICP to the support centre at the end
  double max_icp_error = 0.0;
};

class StandingObserver {
 public:
  StandingObserver(const PushSpec& push, double settle) : push_(push), settle_(settle) {}

  void observe(const walk::TickView& v) {
    const model::RobotModel& m = v.plant.model();
    const controller::RobotStateInput& s = v.state;
    if (s.tick == 0) {
      for (int f = 0; f < 2; ++f) feet0_[f] = v.plant.link_pose(m.foot_link[f]).translation();
      pelvis0_ = s.base.translation().z();
    }
    for (int f = 0; f < 2; ++f)
      result.max_slip =
          std::max(result.max_slip, (v.plant.link_pose(m.foot_link[f]).translation() - feet0_[f]).head<2>().norm());
    result.pelvis_drift = std::abs(s.base.translation().z() - pelvis0_);
    result.min_pelvis_height = std::min(result.min_pelvis_height, s.base.translation().z());
    // The realised accelerations of tick k-1 against its command.
    if (prev_qd_.size() > 0 && prev_vdot_.size() > 0 && s.time > settle_) {
      for (int j = 0; j < m.num_joints(); ++j) {
        if (m.joints[j].name.find("leg") == std::string::npos || m.joints[j].is_toe) continue;
        const double realised = (s.qd[j] - prev_qd_[j]) / s.tick_period;
        const double e = realised - prev_vdot_[v.controller.dynamics().joint_v(j)];
        err2_ += e * e;
        sig2_ += realised * realised;
        ++count_;
      }
    }
    const bool ok = v.controller.output().qp_ok;
    if (ok) {
      result.max_equality_residual =
          std::max(result.max_equality_residual, v.controller.diagnostics().equality_residual);
      result.max_id_base_residual = std::max(result.max_id_base_residual, v.controller.diagnostics().id_base_residual);
    }
    // Against the ICP the controller holds (standing: the middle of the feet).
    const controller::WalkingStatus& w = v.controller.walking();
    result.final_icp_error = (w.icp.icp - w.icp_reference).norm();
    if (push_.time >= 0 && s.time > push_.time)
      result.max_icp_error = std::max(result.max_icp_error, result.final_icp_error);
    prev_qd_ = s.qd;
    prev_vdot_ = ok ? v.controller.whole_body().vdot : Eigen::VectorXd();
  }

  void finish() {
    if (count_ > 0) {
      result.accel_rms = std::sqrt(err2_ / count_);
      result.accel_signal_rms = std::sqrt(sig2_ / count_);
    }
  }

  RunResult result;

 private:
  PushSpec push_;
  double settle_;
  Eigen::Vector3d feet0_[2];
  double pelvis0_ = 0.0;
  Eigen::VectorXd prev_qd_, prev_vdot_;
  double err2_ = 0.0, sig2_ = 0.0;
  long long count_ = 0;
};

inline RunResult run_closed_loop(const std::string& variant, double seconds, const PushSpec& push = {},
                                 double settle = 1.0) {
  walk::WalkOptions o;
  o.model = variant;
  o.gait.steps = 0;  // stand
  o.gait.closing_step = false;
  o.duration = seconds;
  o.record_ticks = false;
  if (push.time >= 0) {
    plant::ScheduledPush p;
    p.time = push.time;
    p.force = push.force;
    p.duration = push.duration;
    o.pushes.push_back(p);
  }
  StandingObserver observer(push, settle);
  o.observers.push_back([&observer](const walk::TickView& v) { observer.observe(v); });
  const walk::WalkResult w = walk::run_walk(o);
  observer.finish();
  observer.result.end = w.end;
  observer.result.ticks = w.timing.ticks;
  observer.result.fallbacks = w.controller_fallbacks;
  return observer.result;
}

}  // namespace hallux::test
