#include "bench.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "hallux/model/model_files.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/model/static_torques.hpp"
#include "hallux/plant/plant_node.hpp"
#include "hallux/robot_state_t.hpp"
#include "hold_node.hpp"

namespace hallux::bench {
namespace {

using Clock = std::chrono::steady_clock;

double us_since(Clock::time_point t) { return std::chrono::duration<double, std::micro>(Clock::now() - t).count(); }

// The hold law of hallux-hold (tools/hold) evaluated in-process: PD about the
// standing posture plus the static standing torques, same gains.
class Hold {
 public:
  Hold(const model::RobotModel& model, const model::RobotPose& pose, double gravity)
      : q_ref_(pose.q), ff_(model::static_standing_torques(model, pose, gravity)) {
    const tools::HoldGains g;
    kp_ = kd_ = Eigen::VectorXd::Zero(model.num_joints());
    for (int j = 0; j < model.num_joints(); ++j) {
      if (model.joints[j].is_toe) continue;  // passive: the plant ignores its torque
      const std::string& n = model.joints[j].name;
      const bool stiff = n.find("leg") != std::string::npos || n.find("back") != std::string::npos;
      kp_[j] = stiff ? g.kp_leg : g.kp_arm;
      kd_[j] = stiff ? g.kd_leg : g.kd_arm;
    }
  }
  Eigen::VectorXd torques(const plant::Plant& p) const {
    const Eigen::VectorXd q = p.pose().q, qd = p.joint_velocities();
    return ff_ + kp_.cwiseProduct(q_ref_ - q) - kd_.cwiseProduct(qd);
  }

 private:
  Eigen::VectorXd q_ref_, ff_, kp_, kd_;
};

struct Setup {
  model::RobotModel model;
  plant::PlantOptions options;
  model::RobotPose standing;
};

Setup make_setup(const BenchOptions& o) {
  Setup s;
  s.options = o.plant;
  s.options.model_path = model::resolve_model(o.model);
  s.model = model::load_urdf(s.options.model_path);
  s.standing = model::solve_standing_pose(s.model, {}).pose;
  return s;
}

// Every q and u of the plant after the ticks, for bitwise comparison.
std::vector<double> trajectory_end(const Setup& s, const std::vector<Eigen::VectorXd>& taus, bool fill) {
  plant::Plant plant(s.model, s.options);
  plant.reset(s.standing);
  robot_state_t msg;
  for (const Eigen::VectorXd& tau : taus) {
    plant.step(tau);
    if (fill) plant.fill_state(msg);
  }
  const model::RobotPose p = plant.pose();
  const Eigen::VectorXd qd = plant.joint_velocities();
  std::vector<double> y(p.q.data(), p.q.data() + p.q.size());
  y.insert(y.end(), qd.data(), qd.data() + qd.size());
  const Eigen::Vector3d com = plant.centre_of_mass();
  y.insert(y.end(), com.data(), com.data() + 3);
  return y;
}

}  // namespace

std::string check_torque_changes(const BenchOptions& o) {
  const Setup s = make_setup(o);
  const Eigen::VectorXd a = model::static_standing_torques(s.model, s.standing, s.options.gravity);
  Eigen::VectorXd b = a;
  for (int j = 0; j < s.model.num_joints(); ++j)
    if (!s.model.joints[j].is_toe) b[j] += 5.0;  // N m on every actuated joint
  const auto ab_filled = trajectory_end(s, {a, b}, true);
  const auto ab_plain = trajectory_end(s, {a, b}, false);
  const auto ab_again = trajectory_end(s, {a, b}, true);
  const auto aa = trajectory_end(s, {a, a}, true);
  if (ab_filled != ab_plain) return "fill_state between ticks changed the trajectory";
  if (ab_filled != ab_again) return "a fresh Plant gave a different trajectory for the same torques";
  if (ab_filled == aa) return "the second tick's torques were not applied (stale force)";
  return "";
}

Timing summarise(std::vector<double> us) {
  Timing t;
  if (us.empty()) return t;
  std::sort(us.begin(), us.end());
  auto at = [&](double f) { return us[static_cast<size_t>(f * static_cast<double>(us.size() - 1) + 0.5)]; };
  t.p50 = at(0.50);
  t.p99 = at(0.99);
  t.max = us.back();
  t.mean = std::accumulate(us.begin(), us.end(), 0.0) / static_cast<double>(us.size());
  return t;
}

InProcessResult run_in_process(const BenchOptions& o) {
  const Setup s = make_setup(o);
  plant::Plant plant(s.model, s.options);
  const Hold hold(s.model, s.standing, s.options.gravity);
  plant.reset(s.standing);
  robot_state_t msg;
  const long long settle = std::lround(o.settle / s.options.tick);
  for (long long k = 0; k < settle; ++k) plant.step(hold.torques(plant));

  InProcessResult r;
  r.integrator_step = plant.integrator_step();
  const double z0 = plant.link_pose(0).translation().z();
  const Eigen::Vector3d foot0[2] = {plant.link_pose(s.model.foot_link[0]).translation(),
                                    plant.link_pose(s.model.foot_link[1]).translation()};
  const long long n = std::lround(o.seconds / s.options.tick);
  std::vector<double> step_us, fill_us;
  step_us.reserve(static_cast<size_t>(n));
  fill_us.reserve(static_cast<size_t>(n));
  const auto start = Clock::now();
  for (long long k = 0; k < n; ++k) {
    const Eigen::VectorXd tau = hold.torques(plant);
    auto t = Clock::now();
    plant.step(tau);
    step_us.push_back(us_since(t));
    t = Clock::now();
    plant.fill_state(msg);
    fill_us.push_back(us_since(t));
    // Cheap next to the step; the same slip and drift the standing test bounds.
    r.worst_drift = std::max(r.worst_drift, std::abs(plant.link_pose(0).translation().z() - z0));
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector3d d = plant.link_pose(s.model.foot_link[side]).translation() - foot0[side];
      r.worst_slip = std::max(r.worst_slip, d.head<2>().norm());
    }
  }
  r.wall_seconds = us_since(start) * 1e-6;
  r.sim_seconds = static_cast<double>(n) * s.options.tick;
  r.step = summarise(std::move(step_us));
  r.fill_state = summarise(std::move(fill_us));
  return r;
}

NodeResult run_node_loop(const BenchOptions& o) {
  const Setup s = make_setup(o);
  lcm::LCM lcm("memq://");
  plant::Plant plant(s.model, s.options);
  tools::HoldNode hold(lcm, s.model);
  plant::PlantNodeOptions nopt;
  nopt.duration = o.seconds;
  nopt.quiet = true;
  plant::PlantNode node(lcm, plant, s.standing, nopt);
  const auto start = Clock::now();
  NodeResult r;
  r.finished = node.run() == plant::RunEnd::Finished;
  r.wall_seconds = us_since(start) * 1e-6;
  r.sim_seconds = plant.time();
  return r;
}

}  // namespace hallux::bench
