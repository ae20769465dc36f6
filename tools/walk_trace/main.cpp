// hallux-walk-trace: the walk in one loop without LCM (plant, walking plan,
// controller called directly), for tuning the controller.  Prints a line of
// the controller's numbers every --print-every ticks and writes a per-tick
// CSV (--csv) to plot ICP/CMP, knees, feet and forces.  The real runs use the
// LCM nodes (hallux-walk, tools/hallux); this one has no touchdown replanning.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <algorithm>
#include <string>

#include "hallux/controller/whole_body_controller.hpp"
#include "hallux/model/model_files.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/planner/footsteps.hpp"
#include "hallux/planner/messages.hpp"
#include "hallux/planner/walking_plan.hpp"
#include "hallux/plant/plant_cli.hpp"
#include "hallux/plant/plant.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/walking_plan_t.hpp"
#include "tick_timing.hpp"

int main(int argc, char** argv) {
  using namespace hallux;
  CLI::App app{"hallux-walk-trace: plant + walking plan + whole-body controller in one loop (no LCM), printing\n"
               "the controller's numbers and writing a per-tick CSV, for tuning the walk."};
  std::string model_name = "toe", csv_path;
  double duration = 0.0, start_delay = 1.0;
  int print_every = 50;
  planner::GaitParameters gait;
  controller::ControllerOptions copt;
  app.add_option("--model", model_name, "flat, toe or a URDF path")->capture_default_str();
  app.add_option("--duration", duration, "simulated s (0: the plan's end + 1.5 s)")->capture_default_str();
  app.add_option("--start-delay", start_delay, "s standing before the first step")->capture_default_str();
  app.add_option("--steps", gait.steps, "forward steps")->capture_default_str();
  app.add_option("--step-length", gait.step_length, "m")->capture_default_str();
  app.add_option("--swing-time", gait.swing_time, "s")->capture_default_str();
  app.add_option("--transfer-time", gait.transfer_time, "s")->capture_default_str();
  app.add_option("--swing-height", gait.swing_height, "m")->capture_default_str();
  app.add_option("--print-every", print_every, "ticks between lines (0: none)")->capture_default_str();
  app.add_option("--csv", csv_path, "per-tick CSV output");
  app.add_option("--k-icp", copt.icp.k_icp_walking, "walking ICP gain")->capture_default_str();
  app.add_option("--w-swing", copt.w_swing, "")->capture_default_str();
  app.add_option("--kp-swing", copt.kp_swing, "")->capture_default_str();
  app.add_option("--kd-swing", copt.kd_swing, "")->capture_default_str();
  app.add_option("--w-knee", copt.w_knee, "")->capture_default_str();
  app.add_option("--kp-foot", copt.kp_foot, "")->capture_default_str();
  app.add_option("--kd-foot", copt.kd_foot, "")->capture_default_str();
  app.add_option("--kp-toe-link", copt.kp_toe_link, "")->capture_default_str();
  app.add_option("--w-toe-limit", copt.w_toe_limit, "")->capture_default_str();
  app.add_option("--toe-off-load-share", copt.toe_off_load_share, "")->capture_default_str();
  app.add_option("--kp-knee-straight", copt.kp_knee_straight, "")->capture_default_str();
  app.add_option("--kp-knee-bent", copt.kp_knee_bent, "")->capture_default_str();
  app.add_option("--w-z-walk", copt.w_linear_momentum_z_walking, "")->capture_default_str();
  app.add_option("--w-lin", copt.w_linear_momentum, "")->capture_default_str();
  app.add_option("--w-ang", copt.w_angular_momentum, "")->capture_default_str();
  app.add_option("--w-posture", copt.w_posture, "")->capture_default_str();
  app.add_option("--w-pelvis", copt.w_pelvis, "")->capture_default_str();
  app.add_option("--knee-straight", copt.knee.knee[1], "rad")->capture_default_str();
  bool no_toe_off = false, timing = false;
  app.add_flag("--timing", timing, "print controller tick time p50/p99 by part at the end");
  double toe_stiffness = 0.0, toe_damping = -1.0;
  app.add_option("--toe-damping", toe_damping, "N m s/rad (<0: the plant's default), plant and controller");
  app.add_option("--toe-stiffness", toe_stiffness, "N m/rad (0: the plant's default), plant and controller");
  app.add_flag("--no-toe-off", no_toe_off, "never roll onto the toes / front edge");
  plant::PlantOptions popt;
  plant::add_plant_options(app, popt);
  CLI11_PARSE(app, argc, argv);
  copt.toe_off = !no_toe_off;
  copt.knee.knee[0] = copt.knee.knee[1];

  const model::RobotModel robot = model::load_urdf(model::resolve_model(model_name));
  popt.model_path = robot.source;
  if (toe_stiffness > 0.0) popt.toe_stiffness = toe_stiffness;
  if (toe_damping >= 0.0) popt.toe_damping = toe_damping;
  plant::Plant plant(robot, popt);
  const model::RobotPose start = model::solve_standing_pose(robot, {}).pose;
  plant.reset(start);
  copt.toe_stiffness = popt.toe_stiffness;
  copt.toe_damping = popt.toe_damping;
  controller::WholeBodyController wbc(robot, copt, &start);
  controller::StateDecoder decoder(robot);
  controller::WalkingPlanDecoder plan_decoder(robot);

  robot_state_t msg;
  plant.fill_state(msg);
  const std::vector<planner::Foothold> feet = planner::footholds_from_pose(robot, start);
  const planner::PlannerSetup setup = planner::make_setup(robot, gait, msg.com[2]);
  planner::WalkingPlan plan(setup, feet, Eigen::Vector2d(msg.com[0], msg.com[1]));
  const planner::Foothold initial[2] = {feet[0], feet[1]};
  plan.start(start_delay, planner::make_footsteps(initial, gait));
  if (duration <= 0.0) duration = plan.end_time() + 1.5;
  const auto& last = plan.feet_before(static_cast<int>(plan.steps().size()));
  std::printf("plan: %zu steps, ends at %.2f s; final feet L (%.3f %.3f) R (%.3f %.3f)\n", plan.steps().size(),
              plan.end_time(), last[0].position.x(), last[0].position.y(), last[1].position.x(), last[1].position.y());

  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    csv << "t,com_x,com_y,com_z,icp_x,icp_y,icp_ref_x,icp_ref_y,cmp_x,cmp_y,knee_l,knee_r,knee_des_l,knee_des_r,"
           "kstate_l,kstate_r,mode_l,mode_r,fz_l,fz_r,fx_l,fx_r,plant_fz_l,plant_fz_r,toe_l,toe_r,foot_lx,foot_lz,"
           "foot_rx,foot_rz,pelvis_z,qp_ok,tau_max,tau_max_joint,vdot_max,measured_cmp_x,measured_cmp_y,plant_toe_fz_l,"
           "plant_toe_fz_r,toe_rate_l,toe_rate_r,tau_aky_l,tau_aky_r\n";
  }
  const int kl = robot.find_joint("l_leg_kny"), kr = robot.find_joint("r_leg_kny");
  const int al = robot.find_joint("l_leg_aky"), ar = robot.find_joint("r_leg_aky");
  controller::RobotStateInput in;
  std::string err;
  const long long ticks = static_cast<long long>(duration * 1000 + 0.5);
  int failures = 0;
  std::vector<Eigen::Vector2d> anchor[2];
  bool anchored[2] = {false, false};
  double max_slide = 0.0, max_slide_t = 0.0;
  int max_slide_foot = 0;
  double swing_err2 = 0.0, swing_sig2 = 0.0;
  long long swing_n = 0;
  tools::TickTiming timing_all, timing_walk;
  for (long long k = 0; k < ticks; ++k) {
    const double t = k * 1e-3;
    plant.fill_state(msg);
    if (!decoder.decode(msg, in, err)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 1;
    }
    const walking_plan_t pm = planner::to_message(plan, plan.sample(t), k, msg.utime, gait.preview_steps);
    controller::WalkingCommand cmd;
    if (!plan_decoder.decode(pm, cmd, err)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 1;
    }
    wbc.set_walking_command(cmd);
    const controller::ControllerOutput& out = wbc.update(in);
    if (!out.qp_ok) ++failures;
    timing_all.add(out);
    if (out.walking) timing_walk.add(out);
    Eigen::VectorXd tau = out.tau;
    for (int j = 0; j < robot.num_joints(); ++j) tau[j] += out.kp[j] * (out.q_des[j] - in.q[j]) - out.kd[j] * in.qd[j];
    const plant::FootWrenches fw = plant.foot_wrenches();
    // Slide per stance: the least-moved sole point since the stance began.
    for (int f = 0; f < 2; ++f) {
      const bool stance = out.foot_mode[f] == controller::FootMode::Support || out.foot_mode[f] == controller::FootMode::ToeOff;
      std::vector<Eigen::Vector2d> pts;
      for (const model::ContactPoint& c : robot.contacts)
        if (c.foot == f) pts.push_back((plant.link_pose(c.link) * c.sole_point()).head<2>());
      if (!stance) { anchored[f] = false; continue; }
      if (!anchored[f]) { anchor[f] = pts; anchored[f] = true; continue; }
      double least = 1e9;
      for (size_t i = 0; i < pts.size(); ++i) least = std::min(least, (pts[i] - anchor[f][i]).norm());
      if (least > max_slide) max_slide = least, max_slide_t = t, max_slide_foot = f;
    }
    const Eigen::Vector3d fl = plant.link_pose(robot.foot_link[0]).translation();
    const Eigen::Vector3d fr = plant.link_pose(robot.foot_link[1]).translation();
    const int tl = robot.toe_joint[0], tr = robot.toe_joint[1];
    if (csv.is_open()) {
      csv << t << ',' << out.com.x() << ',' << out.com.y() << ',' << out.com.z() << ',' << out.icp.icp.x() << ','
          << out.icp.icp.y() << ',' << out.icp_reference.x() << ',' << out.icp_reference.y() << ','
          << out.icp.cmp.x() << ',' << out.icp.cmp.y() << ',' << in.q[kl] << ',' << in.q[kr] << ','
          << out.knee_desired[0] << ',' << out.knee_desired[1] << ',' << static_cast<int>(out.knee_state[0]) << ','
          << static_cast<int>(out.knee_state[1]) << ',' << static_cast<int>(out.foot_mode[0]) << ','
          << static_cast<int>(out.foot_mode[1]) << ',' << out.foot_force[0].z() << ',' << out.foot_force[1].z()
          << ',' << out.foot_force[0].x() << ',' << out.foot_force[1].x() << ',' << fw.foot[0][2] + fw.toe[0][2]
          << ',' << fw.foot[1][2] + fw.toe[1][2] << ',' << (tl >= 0 ? in.q[tl] : 0.0) << ','
          << (tr >= 0 ? in.q[tr] : 0.0) << ',' << fl.x() << ',' << fl.z() << ',' << fr.x() << ',' << fr.z() << ','
          << in.base.translation().z() << ',' << out.qp_ok << ',';
      int jmax = 0;
      for (int j = 0; j < robot.num_joints(); ++j)
        if (std::abs(tau[j]) > std::abs(tau[jmax])) jmax = j;
      csv << tau[jmax] << ',' << robot.joints[jmax].name << ',' << out.vdot.cwiseAbs().maxCoeff() << ',';
      if (out.have_measured_cmp) csv << out.measured_cmp.x() << ',' << out.measured_cmp.y();
      else csv << ',';
      csv << ',' << fw.toe[0][2] << ',' << fw.toe[1][2] << ',' << (tl >= 0 ? in.qd[tl] : 0.0) << ','
          << (tr >= 0 ? in.qd[tr] : 0.0) << ',' << tau[al] << ',' << tau[ar] << '\n';
    }
    if (print_every > 0 && k % print_every == 0) {
      std::printf("t %.3f %s sup %d sw %d ph %.2f | modes %s/%s knees %s %.2f/%.2f %s %.2f/%.2f | com (%.3f %.3f %.3f) "
                  "icp (%.3f %.3f) ref (%.3f %.3f) cmp (%.3f %.3f) | Fz cmd %.0f/%.0f plant %.0f/%.0f | it %d\n",
                  t, out.qp_ok ? "ok" : out.status.c_str(), static_cast<int>(cmd.support), cmd.swing_side,
                  cmd.swing_phase, to_string(out.foot_mode[0]), to_string(out.foot_mode[1]),
                  to_string(out.knee_state[0]), in.q[kl], out.knee_desired[0], to_string(out.knee_state[1]), in.q[kr],
                  out.knee_desired[1], out.com.x(), out.com.y(), out.com.z(), out.icp.icp.x(), out.icp.icp.y(),
                  out.icp_reference.x(), out.icp_reference.y(), out.icp.cmp.x(), out.icp.cmp.y(),
                  out.foot_force[0].z(), out.foot_force[1].z(), fw.foot[0][2] + fw.toe[0][2],
                  fw.foot[1][2] + fw.toe[1][2], out.qp_iterations);
      double fz = 0, mx = 0, my = 0;
      for (int f = 0; f < 2; ++f) {
        fz += fw.foot[f][2] + fw.toe[f][2];
        mx += fw.foot[f][3] + fw.toe[f][3];
        my += fw.foot[f][4] + fw.toe[f][4];
      }
      std::printf("   plant CoP (%.3f %.3f)  costs:", fz > 1 ? -my / fz : 0.0, fz > 1 ? mx / fz : 0.0);
      for (const auto& [name, c] : out.task_costs) std::printf(" %s %.3g", name.c_str(), c);
      std::printf("\n");
      if (cmd.swing_side >= 0) {
        const Eigen::Vector3d e = cmd.swing.pose.translation() - plant.link_pose(robot.foot_link[cmd.swing_side]).translation();
        std::printf("   swing err (%.3f %.3f %.3f)\n", e.x(), e.y(), e.z());
      }
    }
    // Swing-leg joints in free motion: do the commanded accelerations happen?
    if (cmd.swing_side >= 0 && cmd.swing_phase > 0.1 && cmd.swing_phase < 0.9 && out.qp_ok) {
      const std::string prefix = cmd.swing_side == 0 ? "l_leg_" : "r_leg_";
      const Eigen::VectorXd qd0 = in.qd;
      const Eigen::VectorXd vd = out.vdot;
      plant.step(tau);
      const Eigen::VectorXd qd1 = plant.joint_velocities();
      for (int j = 0; j < robot.num_joints(); ++j) {
        if (robot.joints[j].name.rfind(prefix, 0) != 0 || robot.joints[j].is_toe) continue;
        const double realised = (qd1[j] - qd0[j]) / 1e-3, e = realised - vd[wbc.dynamics().joint_v(j)];
        swing_err2 += e * e, swing_sig2 += realised * realised, ++swing_n;
      }
    } else {
      plant.step(tau);
    }
    if (plant.pose().base.translation().z() < 0.55) {
      std::printf("FELL at t %.3f (pelvis z %.3f)\n", t, plant.pose().base.translation().z());
      if (timing) timing_walk.print("controller tick time, while walking (up to the fall)");
      return 3;
    }
  }
  const Eigen::Vector3d fl = plant.link_pose(robot.foot_link[0]).translation();
  const Eigen::Vector3d fr = plant.link_pose(robot.foot_link[1]).translation();
  std::printf("end t %.2f: feet L (%.3f %.3f) R (%.3f %.3f), QP failures %d\n", duration, fl.x(), fl.y(), fr.x(), fr.y(),
              failures);
  std::printf("largest slide of a stance foot (least-moved sole point since its touchdown): %.3f m, %s foot at t %.3f\n",
              max_slide, max_slide_foot == 0 ? "left" : "right", max_slide_t);
  if (swing_n > 0)
    std::printf("swing-leg joints, 10-90 %% of swing: commanded vs realised acceleration RMS error %.3f rad/s^2, "
                "realised RMS %.3f rad/s^2\n",
                std::sqrt(swing_err2 / swing_n), std::sqrt(swing_sig2 / swing_n));
  if (timing) {
    timing_all.print("controller tick time, whole run");
    timing_walk.print("controller tick time, while walking");
  }
  return 0;
}
