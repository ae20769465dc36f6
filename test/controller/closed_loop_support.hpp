#pragma once
// A closed-loop run in one process over memq://: PlantNode + ControllerNode,
// with a recorder that measures slip, pelvis height, QP residuals and the
// match between commanded and realised accelerations, and applies a push.

#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <memory>

#include "controller_test_support.hpp"
#include "hallux/controller/controller_node.hpp"
#include "hallux/joint_command_t.hpp"
#include "hallux/plant/plant_node.hpp"

namespace hallux::test {

struct PushSpec {
  double time = -1.0;  // s; < 0: none
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N on the pelvis origin
  double duration = 0.1;
};

struct RunResult {
  plant::RunEnd end = plant::RunEnd::Error;
  long long ticks = 0;
  long long fallbacks = 0;
  double max_slip = 0.0;           // m, horizontal, either foot, from tick 0
  double pelvis_drift = 0.0;       // m, |z(end) - z(0)|
  double min_pelvis_height = 1e9;
  double max_equality_residual = 0.0;
  double max_id_base_residual = 0.0;
  double accel_rms = 0.0;          // rad/s^2, leg joints, commanded vs realised, after settle
  double accel_signal_rms = 0.0;   // rad/s^2, RMS of the realised leg accelerations there
  double final_icp_error = 0.0;    // m, ICP to the support centre at the end
  double max_icp_error = 0.0;
};

class Recorder {
 public:
  Recorder(lcm::LCM& lcm, plant::Plant& plant, controller::ControllerNode& node, const PushSpec& push,
           double settle)
      : plant_(plant), node_(node), push_(push), settle_(settle), decoder_(plant.model()) {
    lcm.subscribe("ROBOT_STATE", &Recorder::on_state, this);
    lcm.subscribe("JOINT_COMMAND", &Recorder::on_command, this);
  }

  void on_command(const lcm::ReceiveBuffer*, const std::string&, const joint_command_t* cmd) {
    const controller::ControllerOutput& out = node_.controller().output();
    commanded_tick_ = cmd->tick;
    commanded_vdot_ = out.vdot;
    if (out.qp_ok) {
      result.max_equality_residual = std::max(result.max_equality_residual, out.equality_residual);
      result.max_id_base_residual = std::max(result.max_id_base_residual, out.id_base_residual);
    }
    // Against the ICP the controller holds (standing: the middle of the
    // support polygon it can load), not a mean of sole points.
    result.final_icp_error = (out.icp.icp - out.icp_reference).norm();
    if (cmd->tick * 1e-3 > push_.time && push_.time >= 0)
      result.max_icp_error = std::max(result.max_icp_error, result.final_icp_error);
  }

  void on_state(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* msg) {
    if (msg->tick <= last_tick_) return;  // a re-sent state
    controller::RobotStateInput s;
    std::string err;
    if (!decoder_.decode(*msg, s, err)) return;
    const model::RobotModel& m = plant_.model();
    if (msg->tick == 0) {
      for (int f = 0; f < 2; ++f) feet0_[f] = plant_.link_pose(m.foot_link[f]).translation();
      pelvis0_ = s.base.translation().z();
    }
    for (int f = 0; f < 2; ++f)
      result.max_slip =
          std::max(result.max_slip, (plant_.link_pose(m.foot_link[f]).translation() - feet0_[f]).head<2>().norm());
    result.pelvis_drift = std::abs(s.base.translation().z() - pelvis0_);
    result.min_pelvis_height = std::min(result.min_pelvis_height, s.base.translation().z());
    // realised accelerations of tick k-1 against its command
    if (have_prev_ && commanded_tick_ == msg->tick - 1 && commanded_vdot_.size() > 0 && msg->tick * 1e-3 > settle_) {
      const auto& dyn = node_.controller().dynamics();
      for (int j = 0; j < m.num_joints(); ++j) {
        if (m.joints[j].name.find("leg") == std::string::npos || m.joints[j].is_toe) continue;
        const double realised = (s.qd[j] - prev_.qd[j]) / 1e-3;
        const double e = realised - commanded_vdot_[dyn.joint_v(j)];
        err2_ += e * e;
        sig2_ += realised * realised;
        ++count_;
      }
    }
    if (push_.time >= 0 && msg->tick == static_cast<long long>(push_.time * 1000 + 0.5))
      plant_.push(0, push_.force, Eigen::Vector3d::Zero(), push_.duration);
    prev_ = s;
    have_prev_ = true;
    last_tick_ = msg->tick;
  }

  void finish() {
    if (count_ > 0) {
      result.accel_rms = std::sqrt(err2_ / count_);
      result.accel_signal_rms = std::sqrt(sig2_ / count_);
    }
  }

  RunResult result;

 private:
  plant::Plant& plant_;
  controller::ControllerNode& node_;
  PushSpec push_;
  double settle_;
  controller::StateDecoder decoder_;
  Eigen::Vector3d feet0_[2];
  double pelvis0_ = 0.0;
  controller::RobotStateInput prev_;
  bool have_prev_ = false;
  long long last_tick_ = -1;
  long long commanded_tick_ = -1;
  Eigen::VectorXd commanded_vdot_;
  double err2_ = 0.0, sig2_ = 0.0;
  long long count_ = 0;
};

inline RunResult run_closed_loop(const std::string& variant, double seconds, const PushSpec& push = {},
                                 double settle = 1.0) {
  lcm::LCM lcm("memq://");
  const model::RobotModel model = model::load_urdf(model_file(variant));
  plant::PlantOptions popt;
  popt.model_path = model.source;
  plant::Plant plant(model, popt);
  const model::RobotPose start = model::solve_standing_pose(model, {}).pose;
  controller::ControllerOptions copt;
  copt.toe_stiffness = popt.toe_stiffness;
  copt.toe_damping = popt.toe_damping;
  controller::WholeBodyController wbc(model, copt, &start);
  controller::ControllerNode node(lcm, wbc);
  Recorder rec(lcm, plant, node, push, settle);
  plant::PlantNodeOptions options;
  options.duration = seconds;
  options.quiet = true;
  plant::PlantNode pn(lcm, plant, start, options);
  rec.result.end = pn.run();
  rec.finish();
  rec.result.ticks = plant.tick();
  rec.result.fallbacks = node.fallbacks();
  return rec.result;
}

}  // namespace hallux::test
