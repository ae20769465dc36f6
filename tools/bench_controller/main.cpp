// hallux-bench-controller: the whole-body controller closed around the plant
// in one process (no LCM), timing each part of a tick.  --print-every shows
// the controller's numbers while tuning; --push-* applies a push.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "hallux/controller/whole_body_controller.hpp"
#include "hallux/model/model_files.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/plant/plant.hpp"
#include "hallux/robot_state_t.hpp"

namespace {

struct Stats {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  double pct(double p) {
    if (v.empty()) return 0.0;
    std::vector<double> s = v;
    const size_t k = std::min(s.size() - 1, static_cast<size_t>(p * static_cast<double>(s.size())));
    std::nth_element(s.begin(), s.begin() + static_cast<long>(k), s.end());
    return s[k];
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace hallux;
  CLI::App app{"hallux-bench-controller: whole-body QP controller closed around the Simbody plant in one\n"
               "process. Prints tick time p50/p99 (dynamics, QP build, QP solve, inverse dynamics), QP\n"
               "iterations and the closed-loop real-time factor."};
  std::string model_name = "toe";
  double duration = 5.0, push_force = 0.0, push_time = 1.0, push_duration = 0.1;
  std::string push_dir = "x";
  int print_every = 0;
  bool print_contacts = false;
  controller::ControllerOptions copt;
  app.add_option("--model", model_name, "flat, toe or a URDF path")->capture_default_str();
  app.add_option("--duration", duration, "simulated s")->capture_default_str();
  app.add_option("--push-force", push_force, "N on the pelvis (0: none)")->capture_default_str();
  app.add_option("--push-dir", push_dir, "x or y")->capture_default_str();
  app.add_option("--push-time", push_time, "s")->capture_default_str();
  app.add_option("--push-duration", push_duration, "s")->capture_default_str();
  app.add_option("--print-every", print_every, "ticks between diagnostic lines (0: none)")->capture_default_str();
  app.add_flag("--print-contacts", print_contacts, "with --print-every: per-point forces of the left foot");
  app.add_option("--k-icp", copt.icp.k_icp, "ICP feedback gain")->capture_default_str();
  app.add_option("--w-foot", copt.w_foot, "")->capture_default_str();
  app.add_option("--w-lin", copt.w_linear_momentum, "")->capture_default_str();
  app.add_option("--w-ang", copt.w_angular_momentum, "")->capture_default_str();
  app.add_option("--w-posture", copt.w_posture, "")->capture_default_str();
  app.add_option("--w-pelvis", copt.w_pelvis, "")->capture_default_str();
  app.add_option("--w-chest", copt.w_chest, "")->capture_default_str();
  app.add_option("--w-vdot", copt.w_vdot, "")->capture_default_str();
  app.add_option("--kd-foot", copt.kd_foot, "")->capture_default_str();
  app.add_option("--kp-foot", copt.kp_foot, "")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const model::RobotModel robot = model::load_urdf(model::resolve_model(model_name));
  plant::PlantOptions popt;
  popt.model_path = robot.source;
  plant::Plant plant(robot, popt);
  const model::RobotPose start = model::solve_standing_pose(robot, {}).pose;
  plant.reset(start);
  copt.toe_stiffness = popt.toe_stiffness;
  copt.toe_damping = popt.toe_damping;
  controller::WholeBodyController wbc(robot, copt, &start);
  controller::StateDecoder decoder(robot);

  Stats dyn, build, qp, id, total, iters, plant_us;
  robot_state_t msg;
  controller::RobotStateInput in;
  std::string err;
  const std::pair<Eigen::Vector3d, Eigen::Vector3d> feet0(plant.link_pose(robot.foot_link[0]).translation(),
                                                          plant.link_pose(robot.foot_link[1]).translation());
  const double pelvis0 = plant.pose().base.translation().z();
  int failures = 0;
  double max_slip = 0.0;
  const long long ticks = static_cast<long long>(duration * 1000 + 0.5);
  const auto wall0 = std::chrono::steady_clock::now();
  for (long long k = 0; k < ticks; ++k) {
    if (push_force != 0.0 && k == static_cast<long long>(push_time * 1000)) {
      const Eigen::Vector3d f = push_dir == "y" ? Eigen::Vector3d(0, push_force, 0) : Eigen::Vector3d(push_force, 0, 0);
      plant.push(0, f, Eigen::Vector3d::Zero(), push_duration);
    }
    plant.fill_state(msg);
    if (!decoder.decode(msg, in, err)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 1;
    }
    const controller::ControllerOutput& out = wbc.update(in);
    if (!out.qp_ok) ++failures;
    dyn.add(out.dynamics_us);
    build.add(out.qp_build_us);
    qp.add(out.qp_us);
    id.add(out.id_us);
    total.add(out.total_us);
    iters.add(out.qp_iterations);
    Eigen::VectorXd tau = out.tau;
    for (int j = 0; j < robot.num_joints(); ++j) tau[j] += out.kp[j] * (out.q_des[j] - in.q[j]) - out.kd[j] * in.qd[j];
    const auto p0 = std::chrono::steady_clock::now();
    plant.step(tau);
    plant_us.add(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - p0).count());
    for (int s = 0; s < 2; ++s) {
      const Eigen::Vector3d d = plant.link_pose(robot.foot_link[s]).translation() - (s ? feet0.second : feet0.first);
      max_slip = std::max(max_slip, d.head<2>().norm());
    }
    if (print_every > 0 && k % print_every == 0) {
      std::printf("t %.3f %s com (%.4f %.4f %.4f) icp (%.4f %.4f) cmp (%.4f %.4f) Fz L %.1f R %.1f  pelvis z %.4f "
                  "eq %.1e idb %.1e it %d act %d\n",
                  k * 1e-3, out.qp_ok ? "ok" : out.status.c_str(), out.com.x(), out.com.y(), out.com.z(),
                  out.icp.icp.x(), out.icp.icp.y(), out.icp.cmp.x(), out.icp.cmp.y(), out.foot_force[0].z(),
                  out.foot_force[1].z(), in.base.translation().z(), out.equality_residual, out.id_base_residual,
                  out.qp_iterations, out.active_set_size);
      std::printf("   costs:");
      for (const auto& [name, c] : out.task_costs) std::printf(" %s %.3g", name.c_str(), c);
      std::printf("\n   largest vdot:");
      std::vector<std::pair<double, int>> big;
      for (int j = 0; j < robot.num_joints(); ++j) big.emplace_back(-std::abs(out.vdot[wbc.dynamics().joint_v(j)]), j);
      std::sort(big.begin(), big.end());
      for (int i = 0; i < 4; ++i)
        std::printf(" %s %.2f (q %.3f)", robot.joints[big[i].second].name.c_str(), -big[i].first, in.q[big[i].second]);
      std::printf("  base %.2f  slip %.4f\n", out.vdot.head<6>().norm(), max_slip);
      const plant::FootWrenches fw = plant.foot_wrenches();
      std::printf("   Fxy cmd L (%.2f %.2f) R (%.2f %.2f)  plant L (%.2f %.2f) R (%.2f %.2f)  feet dx L (%.5f %.5f) R (%.5f %.5f)\n",
                  out.foot_force[0].x(), out.foot_force[0].y(), out.foot_force[1].x(), out.foot_force[1].y(),
                  fw.foot[0][0] + fw.toe[0][0], fw.foot[0][1] + fw.toe[0][1], fw.foot[1][0] + fw.toe[1][0], fw.foot[1][1] + fw.toe[1][1],
                  (plant.link_pose(robot.foot_link[0]).translation() - feet0.first).x(), (plant.link_pose(robot.foot_link[0]).translation() - feet0.first).y(),
                  (plant.link_pose(robot.foot_link[1]).translation() - feet0.second).x(), (plant.link_pose(robot.foot_link[1]).translation() - feet0.second).y());
      // Per sole point of the left foot: x in the foot frame, commanded normal
      // force; then the toe angle and the plant's heel/toe normal forces.
      if (print_contacts) {
        const auto& pts = wbc.contacts().points();
        const Eigen::Isometry3d foot = plant.link_pose(robot.foot_link[0]);
        std::printf("   L points (x_foot Fz):");
        for (size_t i = 0; i < pts.size(); ++i)
          if (pts[i].foot == 0)
            std::printf(" %s%.3f %.0f", pts[i].on_toe ? "T" : "H", (foot.inverse() * pts[i].position).x(),
                        out.contact_forces[i].z());
        const int tj = robot.toe_joint[0];
        const plant::FootWrenches fw2 = plant.foot_wrenches();
        std::printf("  toe q %.4f qd %.3f  plant Fz heel %.0f toe %.0f\n", tj >= 0 ? in.q[tj] : 0.0,
                    tj >= 0 ? in.qd[tj] : 0.0, fw2.foot[0][2], fw2.toe[0][2]);
      }
      if (std::getenv("HALLUX_DEBUG")) {
        for (const auto& t : wbc.formulation().tasks()) {
          if (t.identity || t.col != 0 || t.J.cols() != out.vdot.size()) continue;
          {
            const Eigen::VectorXd e = t.J * out.vdot - t.b;
            std::printf("   %s Jx %s\n      b %s\n", t.name.c_str(), [&] { static char buf[2000]; std::string o; for (int i = 0; i < std::min<int>(8, (int)e.size()); ++i) o += std::to_string((t.J * out.vdot)[i]) + " "; snprintf(buf, sizeof buf, "%s", o.c_str()); return buf; }(), [&] { static char buf2[2000]; std::string o; for (int i = 0; i < std::min<int>(8, (int)e.size()); ++i) o += std::to_string(t.b[i]) + " "; snprintf(buf2, sizeof buf2, "%s", o.c_str()); return buf2; }());
          }
        }
      }
    }
    if (plant.pose().base.translation().z() < 0.5) {
      std::printf("FELL at t %.3f\n", k * 1e-3);
      break;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("model %s, %lld ticks, QP variables %d, failures %d\n", robot.name.c_str(), ticks,
              wbc.dynamics().nv() + wbc.contacts().num_rho(), failures);
  std::printf("pelvis z drift %.4f m, max foot slip %.4f m\n", plant.pose().base.translation().z() - pelvis0, max_slip);
  std::printf("%-20s %10s %10s\n", "us", "p50", "p99");
  std::printf("%-20s %10.1f %10.1f\n", "dynamics", dyn.pct(0.5), dyn.pct(0.99));
  std::printf("%-20s %10.1f %10.1f\n", "qp build", build.pct(0.5), build.pct(0.99));
  std::printf("%-20s %10.1f %10.1f\n", "qp solve", qp.pct(0.5), qp.pct(0.99));
  std::printf("%-20s %10.1f %10.1f\n", "inverse dynamics", id.pct(0.5), id.pct(0.99));
  std::printf("%-20s %10.1f %10.1f\n", "controller tick", total.pct(0.5), total.pct(0.99));
  std::printf("%-20s %10.1f %10.1f\n", "plant step", plant_us.pct(0.5), plant_us.pct(0.99));
  std::printf("%-20s %10.0f %10.0f\n", "qp iterations", iters.pct(0.5), iters.pct(0.99));
  std::printf("real-time factor %.2f\n", duration / wall);
  return 0;
}
