#include "trace_observer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hallux::tools {
namespace {
const char* kCsvHeader =
    "t,com_x,com_y,com_z,icp_x,icp_y,icp_ref_x,icp_ref_y,cmp_x,cmp_y,knee_l,knee_r,knee_des_l,knee_des_r,"
    "kstate_l,kstate_r,mode_l,mode_r,fz_l,fz_r,fx_l,fx_r,plant_fz_l,plant_fz_r,toe_l,toe_r,foot_lx,foot_lz,"
    "foot_rx,foot_rz,pelvis_z,qp_ok,tau_max,tau_max_joint,vdot_max,measured_cmp_x,measured_cmp_y,plant_toe_fz_l,"
    "plant_toe_fz_r,toe_rate_l,toe_rate_r,tau_aky_l,tau_aky_r,qp_iterations,active_set,swing_side,swing_phase,"
    "swing_des_x,swing_des_z,swing_des_vz,transfer_phase,load_share_l,load_share_r,foot_pitch_l,foot_pitch_r,"
    "cmd_toe_fz_l,cmd_toe_fz_r,cmd_cop_dx_l,cmd_cop_dx_r,cmd_cmp_x,plant_fx_l,plant_fx_r\n";
}  // namespace

TraceObserver::TraceObserver(const model::RobotModel& robot, int print_every, const std::string& csv_path)
    : robot_(robot), print_every_(print_every) {
  const char* side[2] = {"l_leg_", "r_leg_"};
  for (int s = 0; s < 2; ++s) {
    knee_[s] = robot.find_joint(std::string(side[s]) + "kny");
    ankle_[s] = robot.find_joint(std::string(side[s]) + "aky");
    if (knee_[s] < 0 || ankle_[s] < 0) throw std::invalid_argument(robot.source + ": no knee or ankle pitch joint");
  }
  if (!csv_path.empty()) {
    csv_.open(csv_path);
    if (!csv_) throw std::runtime_error("cannot write " + csv_path);
    csv_ << kCsvHeader;
  }
}

void TraceObserver::observe(const walk::TickView& v) {
  const controller::ControllerOutput& out = v.controller.output();
  if (!out.qp_ok) ++qp_failures_;
  timing_all_.add(v.controller);
  if (v.controller.walking().walking) timing_walk_.add(v.controller);
  track_swing_accelerations(v);
  if (csv_.is_open()) write_csv_row(v);
  if (print_every_ > 0 && v.state.tick % print_every_ == 0) print_line(v);
}

void TraceObserver::write_csv_row(const walk::TickView& v) {
  const controller::RobotStateInput& in = v.state;
  const controller::ControllerOutput& out = v.controller.output();
  const controller::WalkingStatus& w = v.controller.walking();
  const controller::WholeBodyOutput& wb = v.controller.whole_body();
  const plant::FootWrenches fw = v.plant.foot_wrenches();
  // The torque the plant will apply: the command plus its PD part.
  Eigen::VectorXd tau = out.tau;
  for (int j = 0; j < robot_.num_joints(); ++j) tau[j] += out.kp[j] * (out.q_des[j] - in.q[j]) - out.kd[j] * in.qd[j];
  int jmax = 0;
  for (int j = 0; j < robot_.num_joints(); ++j)
    if (std::abs(tau[j]) > std::abs(tau[jmax])) jmax = j;
  const Eigen::Vector3d fl = v.plant.link_pose(robot_.foot_link[0]).translation();
  const Eigen::Vector3d fr = v.plant.link_pose(robot_.foot_link[1]).translation();
  const int tl = robot_.toe_joint[0], tr = robot_.toe_joint[1];
  std::ostream& c = csv_;
  c << in.time << ',' << w.com.x() << ',' << w.com.y() << ',' << w.com.z() << ',' << w.icp.icp.x() << ','
    << w.icp.icp.y() << ',' << w.icp_reference.x() << ',' << w.icp_reference.y() << ',' << w.icp.cmp.x() << ','
    << w.icp.cmp.y() << ',' << in.q[knee_[0]] << ',' << in.q[knee_[1]] << ',' << w.knee_desired[0] << ','
    << w.knee_desired[1] << ',' << static_cast<int>(w.knee_state[0]) << ',' << static_cast<int>(w.knee_state[1]) << ','
    << static_cast<int>(w.foot_mode[0]) << ',' << static_cast<int>(w.foot_mode[1]) << ',' << wb.foot_force[0].z() << ','
    << wb.foot_force[1].z() << ',' << wb.foot_force[0].x() << ',' << wb.foot_force[1].x() << ','
    << fw.foot[0][2] + fw.toe[0][2] << ',' << fw.foot[1][2] + fw.toe[1][2] << ',' << (tl >= 0 ? in.q[tl] : 0.0) << ','
    << (tr >= 0 ? in.q[tr] : 0.0) << ',' << fl.x() << ',' << fl.z() << ',' << fr.x() << ',' << fr.z() << ','
    << in.base.translation().z() << ',' << out.qp_ok << ',' << tau[jmax] << ',' << robot_.joints[jmax].name << ','
    << (wb.vdot.size() > 0 ? wb.vdot.cwiseAbs().maxCoeff() : 0.0) << ',';
  if (w.have_measured_cmp)
    c << w.measured_cmp.x() << ',' << w.measured_cmp.y();
  else
    c << ',';
  c << ',' << fw.toe[0][2] << ',' << fw.toe[1][2] << ',' << (tl >= 0 ? in.qd[tl] : 0.0) << ','
    << (tr >= 0 ? in.qd[tr] : 0.0) << ',' << tau[ankle_[0]] << ',' << tau[ankle_[1]] << ','
    << v.controller.diagnostics().qp_iterations << ',' << v.controller.diagnostics().active_set_size << ',';
  // The planned swing foot target, where the plan has one.
  const controller::WalkingCommand* cmd = v.controller.walking_command();
  if (cmd && cmd->swing_side >= 0)
    c << cmd->swing_side << ',' << cmd->swing_phase << ',' << cmd->swing.pose.translation().x() << ','
      << cmd->swing.pose.translation().z() << ',' << cmd->swing.velocity.z();
  else
    c << "-1,,,,";
  c << ',' << (cmd ? cmd->transfer_phase : -1.0) << ',' << w.load_share[0] << ',' << w.load_share[1];
  // Foot pitch, toe down positive: the angle of the sole's forward axis below the horizontal.
  for (int s = 0; s < 2; ++s) {
    const Eigen::Vector3d forward = v.plant.link_pose(robot_.foot_link[s]).linear().col(0);
    c << ',' << std::asin(std::clamp(-forward.z(), -1.0, 1.0));
  }
  // The QP's force on each toe link and its CoP ahead of the foot link's origin.
  double toe_fz[2] = {0, 0}, fz[2] = {0, 0}, moment_x[2] = {0, 0}, height = 0.0;
  const auto& points = v.controller.core().contacts().points();
  for (size_t i = 0; i < points.size() && i < wb.contact_forces.size(); ++i) {
    const int s = robot_.contacts[i].foot;
    const double f = wb.contact_forces[i].z();
    if (robot_.contacts[i].on_toe) toe_fz[s] += f;
    fz[s] += f;
    moment_x[s] += f * points[i].position.x();
    height += f * points[i].position.z();
  }
  const double origin_x[2] = {fl.x(), fr.x()};
  for (int s = 0; s < 2; ++s) c << ',' << toe_fz[s];
  for (int s = 0; s < 2; ++s) c << ',' << (fz[s] > 1.0 ? moment_x[s] / fz[s] - origin_x[s] : 0.0);
  // The CMP of the QP's net contact force, on the plane of its points (their
  // force-weighted height: terrain is not at z = 0).
  const Eigen::Vector3d net = wb.foot_force[0] + wb.foot_force[1];
  const double pushing = fz[0] + fz[1], ground = pushing > 1.0 ? height / pushing : 0.0;
  c << ',' << (net.z() > 1.0 ? w.com.x() - net.x() / net.z() * (w.com.z() - ground) : 0.0);
  for (int s = 0; s < 2; ++s) c << ',' << fw.foot[s][0] + fw.toe[s][0];
  c << '\n';
}

void TraceObserver::print_line(const walk::TickView& v) const {
  const controller::RobotStateInput& in = v.state;
  const controller::ControllerOutput& out = v.controller.output();
  const controller::WalkingStatus& w = v.controller.walking();
  const controller::WholeBodyOutput& wb = v.controller.whole_body();
  const controller::WalkingCommand* cmd = v.controller.walking_command();
  const plant::FootWrenches fw = v.plant.foot_wrenches();
  std::printf(
      "t %.3f %s sup %d sw %d ph %.2f | modes %s/%s knees %s %.2f/%.2f %s %.2f/%.2f | com (%.3f %.3f %.3f) "
      "icp (%.3f %.3f) ref (%.3f %.3f) cmp (%.3f %.3f) | Fz cmd %.0f/%.0f plant %.0f/%.0f | it %d\n",
      in.time, out.qp_ok ? "ok" : out.status.c_str(), cmd ? static_cast<int>(cmd->support) : -1,
      cmd ? cmd->swing_side : -1, cmd ? cmd->swing_phase : -1.0, to_string(w.foot_mode[0]), to_string(w.foot_mode[1]),
      to_string(w.knee_state[0]), in.q[knee_[0]], w.knee_desired[0], to_string(w.knee_state[1]), in.q[knee_[1]],
      w.knee_desired[1], w.com.x(), w.com.y(), w.com.z(), w.icp.icp.x(), w.icp.icp.y(), w.icp_reference.x(),
      w.icp_reference.y(), w.icp.cmp.x(), w.icp.cmp.y(), wb.foot_force[0].z(), wb.foot_force[1].z(),
      fw.foot[0][2] + fw.toe[0][2], fw.foot[1][2] + fw.toe[1][2], v.controller.diagnostics().qp_iterations);
  double fz = 0, mx = 0, my = 0;
  for (int f = 0; f < 2; ++f) {
    fz += fw.foot[f][2] + fw.toe[f][2];
    mx += fw.foot[f][3] + fw.toe[f][3];
    my += fw.foot[f][4] + fw.toe[f][4];
  }
  std::printf("   plant CoP (%.3f %.3f)  costs:", fz > 1 ? -my / fz : 0.0, fz > 1 ? mx / fz : 0.0);
  for (const auto& [name, cost] : v.controller.diagnostics().task_costs) std::printf(" %s %.3g", name.c_str(), cost);
  std::printf("\n");
  if (cmd && cmd->swing_side >= 0) {
    const Eigen::Vector3d e =
        cmd->swing.pose.translation() - v.plant.link_pose(robot_.foot_link[cmd->swing_side]).translation();
    std::printf("   swing err (%.3f %.3f %.3f)\n", e.x(), e.y(), e.z());
  }
}

// Swing-leg joints move freely: does the commanded acceleration of tick k
// happen between states k and k+1?  (10-90 % of the swing.)
void TraceObserver::track_swing_accelerations(const walk::TickView& v) {
  if (prev_swing_side_ >= 0 && v.state.tick == prev_tick_ + 1) {
    const std::string prefix = prev_swing_side_ == 0 ? "l_leg_" : "r_leg_";
    for (int j = 0; j < robot_.num_joints(); ++j) {
      if (robot_.joints[j].name.rfind(prefix, 0) != 0 || robot_.joints[j].is_toe) continue;
      const double realised = (v.state.qd[j] - prev_qd_[j]) / v.state.tick_period;
      const double e = realised - prev_vdot_[v.controller.dynamics().joint_v(j)];
      swing_err2_ += e * e, swing_sig2_ += realised * realised, ++swing_n_;
    }
  }
  const controller::WalkingCommand* cmd = v.controller.walking_command();
  const bool swinging = cmd && cmd->swing_side >= 0 && cmd->swing_phase > 0.1 && cmd->swing_phase < 0.9;
  prev_swing_side_ = swinging && v.controller.output().qp_ok ? cmd->swing_side : -1;
  prev_tick_ = v.state.tick;
  prev_qd_ = v.state.qd;
  prev_vdot_ = v.controller.whole_body().vdot;
}

void TraceObserver::print_summary(bool timing) const {
  std::printf("QP failures (fallback hold): %lld\n", qp_failures_);
  if (swing_n_ > 0)
    std::printf(
        "swing-leg joints, 10-90 %% of swing: commanded vs realised acceleration RMS error %.3f rad/s^2, "
        "realised RMS %.3f rad/s^2\n",
        std::sqrt(swing_err2_ / swing_n_), std::sqrt(swing_sig2_ / swing_n_));
  if (timing) {
    timing_all_.print("controller tick time, whole run");
    timing_walk_.print("controller tick time, while walking");
  }
}

}  // namespace hallux::tools
