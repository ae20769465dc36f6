#include "hallux/controller/whole_body_controller.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "hallux/model/kinematics.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/model/static_torques.hpp"

namespace hallux::controller {
namespace {

using Clock = std::chrono::steady_clock;
double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

bool is_stiff_joint(const std::string& name) {
  return name.find("leg") != std::string::npos || name.find("back") != std::string::npos;
}

}  // namespace

WholeBodyController::WholeBodyController(const model::RobotModel& model, const ControllerOptions& options,
                                         const model::RobotPose* nominal)
    : model_(model), options_(options), dyn_(model_, options.gravity), contacts_(model_, options.mu) {
  nominal_ = nominal ? *nominal : model::solve_standing_pose(model_, {}).pose;
  if (nominal_.q.size() != model_.num_joints())
    throw std::invalid_argument("WholeBodyController: nominal posture has " + std::to_string(nominal_.q.size()) +
                                " joints, model " + std::to_string(model_.num_joints()));
  chest_link_ = model_.find_link(options_.chest_link);
  if (chest_link_ < 0)
    throw std::invalid_argument("WholeBodyController: no chest link '" + options_.chest_link + "' in " +
                                model_.source + " (set ControllerOptions::chest_link)");
  const auto poses = model::forward_kinematics(model_, nominal_.base, nominal_.q);
  pelvis_des_ = poses[0].linear();
  chest_des_ = poses[chest_link_].linear();
  nominal_com_height_ = model::centre_of_mass(model_, poses).z();
  static_torques_ = model::static_standing_torques(model_, nominal_, options_.gravity);
  eq_rows_ = {0, 1, 2, 3, 4, 5};
  for (int s = 0; s < 2; ++s)
    if (model_.toe_joint[s] >= 0) eq_rows_.push_back(dyn_.joint_v(model_.toe_joint[s]));
  solver_.options().max_iterations = options_.qp_max_iterations;
  static const char* prefix[2] = {"l_leg_", "r_leg_"};
  for (int side = 0; side < 2; ++side) {
    knee_joint_[side] = model_.find_joint(std::string(prefix[side]) + "kny");
    hip_pitch_joint_[side] = model_.find_joint(std::string(prefix[side]) + "hpy");
    ankle_pitch_joint_[side] = model_.find_joint(std::string(prefix[side]) + "aky");
    feet_[side] = FootModeTracker(options_.feet);
    knees_[side] = KneeStateMachine(options_.knee);
    // Front edge of the heel part's sole: the flat foot's terminal-stance pivot.
    double front = -1e9;
    for (const model::ContactPoint& c : model_.contacts)
      if (c.foot == side && !c.on_toe) front = std::max(front, c.sole_point().x());
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (const model::ContactPoint& c : model_.contacts)
      if (c.foot == side && !c.on_toe && c.sole_point().x() > front - 1e-6) sum += c.sole_point(), ++n;
    front_edge_[side] = sum / std::max(n, 1);
    pivot_x_[side] = front_edge_[side].x();
    if (model_.toe_joint[side] >= 0) {
      pivot_x_[side] = model_.joints[model_.toe_joint[side]].origin.translation().x();
      double lever = 0.0;  // mean distance of the toe link's sole points ahead of its joint
      int m = 0;
      for (const model::ContactPoint& c : model_.contacts)
        if (c.foot == side && c.on_toe) lever += c.sole_point().x(), ++m;
      lever = m > 0 ? lever / m : 0.03;
      toe_lever_[side] = lever;
      toe_off_angle_limit_[side] =
          toe_angle_bound(side, options_.toe_off_load_fraction * (dyn_.mass() * options_.gravity));
    }
  }
}

void WholeBodyController::update_walking_state(const RobotStateInput& state) {
  const double t = state.tick * 1e-3;
  const bool walking = have_command_ && command_.walking();
  out_.walking = walking;
  static const WalkingCommand standing;  // without a plan both feet support
  WalkingCommand cmd = walking ? command_ : standing;
  if (!options_.toe_off) cmd.toe_off[0] = cmd.toe_off[1] = false;
  FootEvents ev[2];
  for (int side = 0; side < 2; ++side) {
    const bool contact = state.foot_contact[side] || state.toe_contact[side];
    // The last tick's desired CMP against this foot's pivot line.
    const Eigen::Vector3d cmp(out_.icp.cmp_unclamped.x(), out_.icp.cmp_unclamped.y(), 0.0);
    const bool other_loaded =
        state.vertical_load(1 - side) >= options_.toe_off_min_other_load * dyn_.mass() * options_.gravity;
    const bool ready =
        other_loaded && (foot_hold_[side].inverse() * cmp).x() >= pivot_x_[side] - options_.toe_off_cmp_distance;
    ev[side] = feet_[side].update(side, cmd, contact, ready, t);
    if (ev[side].liftoff) {
      const Eigen::Isometry3d X = dyn_.link_pose(model_.foot_link[side]);
      liftoff_dp_[side] = X.translation() - cmd.swing.pose.translation();
      liftoff_drot_[side] = rotation_log(X.linear() * cmd.swing.pose.linear().transpose());
    }
    if (ev[side].touchdown) {  // hold the foot where it landed
      foot_hold_[side] = dyn_.link_pose(model_.foot_link[side]);
      if (model_.toe_link[side] >= 0) toe_hold_[side] = dyn_.link_pose(model_.toe_link[side]);
    }
  }
  for (int side = 0; side < 2; ++side) {
    KneeStateMachine& k = knees_[side];
    if (ev[side].touchdown) k.own_touchdown(t);
    if (ev[side].liftoff) k.own_liftoff(t);
    if (ev[1 - side].touchdown) k.other_touchdown(t);
    const double own = cmd.swing_side == side ? cmd.swing_phase : -1.0;
    const double other = cmd.swing_side == 1 - side ? cmd.swing_phase : -1.0;
    if (walking && cmd.swing_time > 0.0) k.update(t, cmd.swing_time, own, other);
    out_.foot_mode[side] = feet_[side].mode();
    out_.knee_state[side] = k.state();
  }
}

void WholeBodyController::set_active_contacts() {
  for (ContactPointState& p : contacts_.points()) {
    switch (feet_[p.foot].mode()) {
      case FootMode::Support: p.active = true; break;
      case FootMode::ToeOff:
        p.active = model_.has_toes() ? p.on_toe : p.local.x() > front_edge_[p.foot].x() - 1e-6;
        break;
      case FootMode::Swing:
      case FootMode::Landing: p.active = false; break;
    }
  }
}

// The toe angle a toe link pressed by `load` (N) can hold flat against the
// spring, k |theta| = load * lever, capped at max_toe_off_angle.
double WholeBodyController::toe_angle_bound(int side, double load) const {
  return std::min(options_.max_toe_off_angle, load * toe_lever_[side] / std::max(options_.toe_stiffness, 1e-6));
}

void WholeBodyController::add_toe_limit_tasks(std::vector<TaskRows>& motion, const RobotStateInput& state) {
  const ControllerOptions& o = options_;
  for (int s = 0; s < 2; ++s) {
    const int toe = model_.toe_joint[s];
    if (toe < 0 || feet_[s].mode() != FootMode::ToeOff || !(o.w_toe_limit > 0.0)) continue;
    const double cap = toe_angle_bound(s, o.toe_off_load_share * std::max(0.0, state.vertical_load(s)));
    const double q = state.q[toe], qd = state.qd[toe];
    if (q > -cap) continue;  // one-sided: inside the bound the toe is free
    TaskRows r;
    r.name = s == 0 ? "left_toe_limit" : "right_toe_limit";
    r.col = 0;
    r.J = Eigen::MatrixXd::Zero(1, dyn_.nv());
    r.J(0, dyn_.joint_v(toe)) = 1.0;
    r.b = Eigen::VectorXd::Constant(1, o.kp_toe_limit * (-cap - q) - o.kd_toe_limit * qd);
    r.w = Eigen::VectorXd::Constant(1, o.w_toe_limit);
    motion.push_back(std::move(r));
  }
}

void WholeBodyController::add_foot_tasks(std::vector<TaskRows>& motion, double t) {
  static const char* foot_names[2] = {"left_foot", "right_foot"};
  static const char* toe_names[2] = {"left_toe", "right_toe"};
  const ControllerOptions& o = options_;
  for (int s = 0; s < 2; ++s) {
    const int foot = model_.foot_link[s], toe = model_.toe_link[s];
    switch (feet_[s].mode()) {
      case FootMode::Support:
        motion.push_back(still_link_task(foot_names[s], dyn_, foot, foot_hold_[s], o.kp_foot, o.kd_foot, o.w_foot));
        if (toe >= 0)
          motion.push_back(still_link_task(toe_names[s], dyn_, toe, toe_hold_[s], o.kp_toe_link, o.kd_foot, o.w_foot));
        break;
      case FootMode::ToeOff:
        // Toe model: the toe link stays flat where it is, so the point on the
        // toe axis keeps its place, roll and yaw, and the foot's pitch about
        // the axis is free.  Flat foot: the same about the sole's front edge.
        if (toe >= 0)
          motion.push_back(still_link_task(toe_names[s], dyn_, toe, toe_hold_[s], o.kp_toe_link, o.kd_foot, o.w_foot));
        else
          motion.push_back(pivot_task(foot_names[s], dyn_, foot, front_edge_[s], foot_hold_[s] * front_edge_[s],
                                      o.kp_foot, o.kd_foot, o.w_foot));
        break;
      case FootMode::Swing: {
        // Blend from the lift-off pose onto the plan (smoothstep of the phase).
        const double u = o.swing_blend_phase > 0.0 ? std::clamp(command_.swing_phase / o.swing_blend_phase, 0.0, 1.0) : 1.0;
        const double keep = 1.0 - u * u * (3.0 - 2.0 * u);
        Eigen::Isometry3d target = command_.swing.pose;
        target.translation() += keep * liftoff_dp_[s];
        target.linear() = Eigen::AngleAxisd(keep * liftoff_drot_[s].norm(),
                                            liftoff_drot_[s].norm() > 1e-12 ? liftoff_drot_[s].normalized()
                                                                            : Eigen::Vector3d::UnitZ())
                              .toRotationMatrix() *
                          target.linear();
        motion.push_back(link_pose_task(foot_names[s], dyn_, foot, target, command_.swing.velocity,
                                        command_.swing.acceleration, o.kp_swing, o.kd_swing, o.w_swing));
        break;
      }
      case FootMode::Landing: {
        // Keep descending from the swing's end until the ground is felt.
        Eigen::Isometry3d target = feet_[s].last_swing().pose;
        const Eigen::Vector3d down(0, 0, -o.feet.landing_speed);
        target.translation() += down * (t - feet_[s].landing_since());
        motion.push_back(link_pose_task(foot_names[s], dyn_, foot, target, down, Eigen::Vector3d::Zero(), o.kp_swing,
                                        o.kd_swing, o.w_swing));
        break;
      }
    }
  }
}

PrivilegedPosture WholeBodyController::privileged_targets(const RobotStateInput& state) {
  const int nj = model_.num_joints();
  PrivilegedPosture p;
  p.q = nominal_.q;
  p.kp = Eigen::VectorXd::Constant(nj, options_.kp_posture);
  p.kd = Eigen::VectorXd::Constant(nj, options_.kd_posture);
  p.weight = Eigen::VectorXd::Constant(dyn_.nv(), options_.w_posture);
  const double dt = last_tick_ >= 0 ? std::max(0.0, (state.tick - last_tick_) * 1e-3) : 0.0;
  last_tick_ = state.tick;
  if (!out_.walking) {
    for (int s = 0; s < 2; ++s)
      if (knee_joint_[s] >= 0) knee_target_[s] = state.q[knee_joint_[s]];  // a walk starts from where the knee is
    return p;
  }
  p.extra = Eigen::VectorXd::Zero(dyn_.nv());
  for (int s = 0; s < 2; ++s) {
    const int k = knee_joint_[s];
    if (k < 0) continue;
    const KneeState ks = knees_[s].state();
    const bool straight = ks == KneeState::Straight || ks == KneeState::Straighten;
    double target = knees_[s].desired_knee();
    // Bending a knee whose foot is flat on the ground only drops the pelvis:
    // the Bent knee waits until the foot rolls onto its toes or lifts.
    if (feet_[s].mode() == FootMode::Support) target = std::min(target, options_.knee.knee[2]);
    target = std::max(target, model_.joints[k].lower + options_.knee_limit_margin);
    const int toe = model_.toe_joint[s];
    if (feet_[s].mode() == FootMode::ToeOff && toe >= 0 && state.q[toe] < -toe_off_angle_limit_[s])
      target = std::min(target, knee_target_[s]);  // the heel has risen far enough
    const double step = options_.knee_target_rate * dt;
    knee_target_[s] += std::clamp(target - knee_target_[s], -step, step);
    p.q[k] = knee_target_[s];
    p.kp[k] = straight ? options_.kp_knee_straight : options_.kp_knee_bent;
    p.kd[k] = straight ? options_.kd_knee_straight : options_.kd_knee_bent;
    p.weight[dyn_.joint_v(k)] = options_.w_knee;
    const double a_knee = p.kp[k] * (p.q[k] - state.q[k]) - p.kd[k] * state.qd[k];
    for (int j : {hip_pitch_joint_[s], ankle_pitch_joint_[s]})
      if (j >= 0) p.extra[dyn_.joint_v(j)] = options_.knee_coupling * a_knee;
  }
  return p;
}

const ControllerOutput& WholeBodyController::update(const RobotStateInput& state) {
  const auto t0 = Clock::now();
  const int nv = dyn_.nv(), nrho = contacts_.num_rho(), n = nv + nrho;
  out_.task_costs.clear();

  // --- dynamics ---
  dyn_.set_state(state.base, state.base_omega, state.base_velocity, state.q, state.qd);
  if (!have_holds_) {  // the feet stay where they were on the first tick
    for (int s = 0; s < 2; ++s) {
      foot_hold_[s] = dyn_.link_pose(model_.foot_link[s]);
      if (model_.toe_link[s] >= 0) toe_hold_[s] = dyn_.link_pose(model_.toe_link[s]);
      feet_[s].reset();
      knees_[s].reset(KneeState::Straight, state.tick * 1e-3);
    }
    have_holds_ = true;
  }
  update_walking_state(state);
  set_active_contacts();
  contacts_.update(dyn_);
  Eigen::MatrixXd M_rows;
  dyn_.mass_matrix_rows(eq_rows_, M_rows);
  Eigen::VectorXd h;
  dyn_.bias_forces(h);
  Matrix6X A;
  Vector6 Adot_v;
  dyn_.centroidal_momentum_matrix(A, Adot_v);
  Eigen::MatrixXd JtQ;
  contacts_.generalized_force_map(nv, JtQ);
  const auto t1 = Clock::now();

  // --- ICP feedback -> desired momentum rate ---
  out_.com = dyn_.com();
  out_.com_velocity = dyn_.com_velocity();
  out_.have_measured_cmp = measured_cmp(state, out_.com, 50.0, out_.measured_cmp);
  const Vector6 momentum = A * dyn_.v();
  std::vector<Eigen::Vector2d> support_points;
  Eigen::Vector2d support_centre = Eigen::Vector2d::Zero();
  int n_centre = 0;
  for (const ContactPointState& p : contacts_.points()) {
    if (!p.active) continue;
    ++n_centre;
    // A toe point in full support can only push as hard as the toe spring
    // holds it: for the CMP it counts at the toe hinge (seen: the CMP on the
    // toe tips bent the toes up and the feet slid).
    if (p.on_toe && feet_[p.foot].mode() == FootMode::Support) {
      const Eigen::Isometry3d toe = dyn_.link_pose(p.link);
      support_points.push_back((toe * Eigen::Vector3d(0.0, p.local.y(), p.local.z())).head<2>());
    } else {
      support_points.push_back(p.position.head<2>());
    }
  }
  // The standing ICP goes over the mean of the sole points (the standing
  // pose's CoM).  Over the mean as the CMP sees them (toe points at the
  // hinge, 1.7 cm further back) left more room forwards, but moving there
  // from the standing pose made the toe model's feet slip 2 cm in 10 s.
  for (const ContactPointState& p : contacts_.points())
    if (p.active) support_centre += p.position.head<2>();
  if (n_centre > 0) support_centre /= static_cast<double>(n_centre);
  const SupportPolygon support(support_points);
  IcpReference ref;
  if (out_.walking) {
    ref = command_.icp;
    if (ref.com_height <= 0.0) ref.com_height = nominal_com_height_;
  } else {
    // Standing: the support centre, either now or latched on the first tick.
    // Latching fights a creep of the feet, but the plant's friction is
    // viscous below its transition velocity, so the forward force that
    // fights it makes the feet creep more (seen: 8 mm in 10 s); following
    // the feet is the default.
    if (!have_standing_centre_ || !options_.latch_standing_centre) {
      standing_centre_ = support_centre;
      have_standing_centre_ = true;
    }
    ref.icp = standing_centre_;
    ref.com_height = nominal_com_height_;
  }
  out_.icp_reference = ref.icp;
  IcpGains gains = options_.icp;
  if (out_.walking) gains.k_icp = gains.k_icp_walking;
  out_.icp = icp_feedback(out_.com, out_.com_velocity, momentum.head<3>(), dyn_.mass(), options_.gravity, ref,
                          support, gains);

  // --- formulation ---
  formulation_.reset(n);
  Vector6 wm;
  wm << Eigen::Vector3d::Constant(options_.w_angular_momentum), Eigen::Vector3d::Constant(options_.w_linear_momentum);
  Vector6 hdot_des = out_.icp.hdot_des;
  if (out_.walking) {
    // No height target while walking (the knees set it); only the vertical
    // velocity is damped, lightly, so a toe-off cannot ask for 2.7 m g.
    wm[5] = options_.w_linear_momentum_z_walking;
    hdot_des[5] = -dyn_.mass() * options_.kd_height_walking * out_.com_velocity.z();
  }
  formulation_.add_task(momentum_rate_task(A, Adot_v, hdot_des, wm));

  std::vector<TaskRows> motion;
  motion.push_back(orientation_task("pelvis", dyn_, 0, pelvis_des_, options_.kp_pelvis, options_.kd_pelvis,
                                    options_.w_pelvis));
  motion.push_back(orientation_task("chest", dyn_, chest_link_, chest_des_, options_.kp_chest, options_.kd_chest,
                                    options_.w_chest));
  add_foot_tasks(motion, state.tick * 1e-3);
  add_toe_limit_tasks(motion, state);
  int motion_rows = 0;
  for (const TaskRows& t : motion) motion_rows += static_cast<int>(t.J.rows());
  Eigen::MatrixXd J_motion(motion_rows, nv);
  int r = 0;
  for (const TaskRows& t : motion) {
    J_motion.middleRows(r, t.J.rows()) = t.J;
    r += static_cast<int>(t.J.rows());
  }
  Eigen::MatrixXd N;
  null_space_projector(J_motion, options_.null_space_damping, N);
  for (TaskRows& t : motion) formulation_.add_task(std::move(t));
  const PrivilegedPosture posture = privileged_targets(state);
  for (int s = 0; s < 2; ++s) out_.knee_desired[s] = knee_joint_[s] >= 0 ? posture.q[knee_joint_[s]] : 0.0;
  formulation_.add_task(privileged_posture_task(dyn_, posture, state.q, state.qd, N));
  TaskRows vdot_reg = regularisation_task("vdot", 0, nv, options_.w_vdot);
  for (int s = 0; s < 2; ++s)  // the passive toes: see privileged_posture_task
    if (model_.toe_joint[s] >= 0) vdot_reg.w[dyn_.joint_v(model_.toe_joint[s])] = options_.w_vdot_toe;
  formulation_.add_task(std::move(vdot_reg));
  formulation_.add_task(regularisation_task("rho", nv, nrho, options_.w_rho));

  // Floating-base and toe rows of M vdot + h = J'Q rho + tau_toe.
  EqualityRows dynamics;
  dynamics.name = "dynamics";
  const int me = static_cast<int>(eq_rows_.size());
  dynamics.A.resize(me, n);
  dynamics.b.resize(me);
  for (int k = 0; k < me; ++k) {
    const int row = eq_rows_[k];
    dynamics.A.row(k).head(nv) = M_rows.row(k);
    dynamics.A.row(k).tail(nrho) = -JtQ.row(row);
    dynamics.b[k] = -h[row];
  }
  for (int s = 0; s < 2; ++s) {
    const int j = model_.toe_joint[s];
    if (j < 0) continue;
    const int k = 6 + (model_.toe_joint[0] >= 0 && s == 1 ? 1 : 0);
    dynamics.b[k] += -options_.toe_stiffness * state.q[j] - options_.toe_damping * state.qd[j];
    const FootMode mode = feet_[s].mode();
    if (mode == FootMode::Swing || mode == FootMode::Landing) {
      // In the air the 0.3 kg toe on its spring rings at ~730 rad/s, beyond
      // what a 1 kHz loop can follow: the QP plans with a still toe and the
      // spring's release is a disturbance (planning with its true 1e5 rad/s^2
      // at lift-off put 1 kN m of coupling torque on the hip for a whole tick).
      dynamics.A.row(k).setZero();
      dynamics.A(k, dyn_.joint_v(j)) = 1.0;
      dynamics.b[k] = 0.0;
    }
  }
  formulation_.add_equality(dynamics);

  Eigen::VectorXd lower(n), upper(n);
  lower.head(nv).setConstant(-std::numeric_limits<double>::infinity());
  upper.setConstant(std::numeric_limits<double>::infinity());
  for (int i = 0; i < contacts_.size(); ++i) {
    const bool active = contacts_.points()[i].active;
    lower.segment<kBasisPerContact>(nv + kBasisPerContact * i).setConstant(active ? options_.rho_min : 0.0);
    if (!active) upper.segment<kBasisPerContact>(nv + kBasisPerContact * i).setZero();
  }
  formulation_.set_bounds(lower, upper);
  formulation_.build(problem_);
  const auto t2 = Clock::now();

  // --- solve ---
  const qp::QpStatus status = solver_.solve(problem_, result_);
  const auto t3 = Clock::now();
  out_.qp_iterations = result_.iterations;
  out_.active_set_size = static_cast<int>(result_.active_set.size());
  out_.qp_objective = result_.objective;
  out_.dynamics_us = micros(t0, t1);
  out_.qp_build_us = micros(t1, t2);
  out_.qp_us = micros(t2, t3);
  if (status != qp::QpStatus::Optimal) {
    fallback(state, std::string("qp ") + qp::to_string(status) + ": " + result_.message);
    out_.total_us = micros(t0, Clock::now());
    return out_;
  }

  // --- inverse dynamics ---
  out_.vdot = result_.x.head(nv);
  out_.rho = result_.x.tail(nrho);
  out_.equality_residual = formulation_.equality_residual(result_.x);
  for (const TaskRows& t : formulation_.tasks()) out_.task_costs.emplace_back(t.name, formulation_.task_cost(t, result_.x));
  out_.contact_forces = contacts_.forces(out_.rho);
  std::vector<PointForce> forces;
  out_.foot_force[0].setZero();
  out_.foot_force[1].setZero();
  for (int i = 0; i < contacts_.size(); ++i) {
    const ContactPointState& p = contacts_.points()[i];
    forces.push_back({p.link, p.position, out_.contact_forces[i]});
    out_.foot_force[p.foot] += out_.contact_forces[i];
  }
  Eigen::VectorXd tau_v;
  dyn_.inverse_dynamics(out_.vdot, forces, tau_v);
  out_.id_base_residual = tau_v.head<6>().cwiseAbs().maxCoeff();
  out_.tau.resize(model_.num_joints());
  for (int j = 0; j < model_.num_joints(); ++j) {
    const model::Joint& joint = model_.joints[j];
    if (joint.is_toe) {
      out_.tau[j] = -options_.toe_stiffness * state.q[j] - options_.toe_damping * state.qd[j];
      continue;
    }
    out_.tau[j] = tau_v[dyn_.joint_v(j)];
    if (options_.compensate_joint_damping) out_.tau[j] += joint.damping * state.qd[j];
  }
  out_.q_des = state.q;
  out_.kp = Eigen::VectorXd::Zero(model_.num_joints());
  out_.kd = Eigen::VectorXd::Zero(model_.num_joints());
  out_.qp_ok = true;
  out_.status = "optimal";
  const auto t4 = Clock::now();
  out_.id_us = micros(t3, t4);
  out_.total_us = micros(t0, t4);
  return out_;
}

void WholeBodyController::fallback(const RobotStateInput& state, const std::string& why) {
  out_.qp_ok = false;
  out_.status = why;
  const int nj = model_.num_joints();
  out_.tau = static_torques_;
  out_.q_des = nominal_.q;
  out_.kp.resize(nj);
  out_.kd.resize(nj);
  for (int j = 0; j < nj; ++j) {
    const bool stiff = is_stiff_joint(model_.joints[j].name);
    out_.kp[j] = stiff ? options_.fallback_kp_leg : options_.fallback_kp_arm;
    out_.kd[j] = stiff ? options_.fallback_kd_leg : options_.fallback_kd_arm;
  }
  out_.vdot = Eigen::VectorXd::Zero(dyn_.nv());
  out_.rho = Eigen::VectorXd::Zero(contacts_.num_rho());
  solver_.reset_warm_start();
  (void)state;
}

}  // namespace hallux::controller
