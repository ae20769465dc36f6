#include "hallux/controller/walking_layer.hpp"

#include <algorithm>
#include <stdexcept>

#include "hallux/model/kinematics.hpp"
#include "motion_goals.hpp"

namespace hallux::controller {
namespace {

// Centre of the front sole edge of the heel part (toe = false: the flat
// foot's terminal-stance pivot) or of the toe link, in that link's frame.
Eigen::Vector3d front_edge(const model::RobotModel& model, int side, bool toe = false) {
  double front = -1e9;
  for (const model::ContactPoint& c : model.contacts)
    if (c.foot == side && c.on_toe == toe) front = std::max(front, c.sole_point().x());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const model::ContactPoint& c : model.contacts)
    if (c.foot == side && c.on_toe == toe && c.sole_point().x() > front - 1e-6) sum += c.sole_point(), ++n;
  return sum / std::max(n, 1);
}

// Centre of one foot's sole points on the heel part (toe = false) or the toe
// link, in that link's frame.
Eigen::Vector3d sole_centre(const model::RobotModel& model, int side, bool toe) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const model::ContactPoint& c : model.contacts)
    if (c.foot == side && c.on_toe == toe) sum += c.sole_point(), ++n;
  return n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d::Zero();
}

// Mean distance of the toe link's sole points ahead of its joint.
double toe_lever(const model::RobotModel& model, int side) {
  double lever = 0.0;
  int m = 0;
  for (const model::ContactPoint& c : model.contacts)
    if (c.foot == side && c.on_toe) lever += c.sole_point().x(), ++m;
  return m > 0 ? lever / m : 0.03;
}

}  // namespace

WalkingLayer::WalkingLayer(const model::RobotModel& model, const ControllerParameters& parameters,
                           const model::RobotPose& nominal, double mass)
    : model_(model), p_(parameters), mass_(mass), nominal_(nominal) {
  chest_link_ = model_.find_link(p_.chest_link);
  if (chest_link_ < 0)
    throw std::invalid_argument("controller: no chest link '" + p_.chest_link + "' in " + model_.source +
                                " (set the parameter chest_link)");
  const auto poses = model::forward_kinematics(model_, nominal_.base, nominal_.q);
  pelvis_des_ = poses[0].linear();
  chest_des_ = poses[chest_link_].linear();
  nominal_com_height_ = model::centre_of_mass(model_, poses).z();
  static const char* prefix[2] = {"l_leg_", "r_leg_"};
  // The per-tick scratch, sized once: every sole point, a wrench goal per foot.
  const size_t points = model_.contacts.size();
  support_points_.reserve(points);
  support_.reserve(points);
  spare_goals_.resize(2);
  for (ContactWrenchGoal& g : spare_goals_) g.points.reserve(points);
  extra_store_.resize(model_.num_joints() + 6);
  for (int side = 0; side < 2; ++side) {
    knee_joint_[side] = model_.find_joint(std::string(prefix[side]) + "kny");
    hip_pitch_joint_[side] = model_.find_joint(std::string(prefix[side]) + "hpy");
    ankle_pitch_joint_[side] = model_.find_joint(std::string(prefix[side]) + "aky");
    feet_[side] = FootModeTracker(p_.feet.modes);
    knees_[side] = KneeStateMachine(p_.knee.states);
    front_edge_[side] = front_edge(model_, side);
    heel_centre_[side] = sole_centre(model_, side, false);
    toe_centre_[side] = sole_centre(model_, side, true);
    toe_tip_[side] = front_edge(model_, side, true);
    pivot_x_[side] = front_edge_[side].x();
    if (model_.toe_joint[side] >= 0) {
      pivot_x_[side] = model_.joints[model_.toe_joint[side]].origin.translation().x();
      toe_lever_[side] = toe_lever(model_, side);
    }
  }
}

void WalkingLayer::update(const RobotStateInput& state, const RobotDynamics& dyn, WholeBodyCommand& out) {
  out.wrench_goals.reserve(spare_goals_.size() + out.wrench_goals.size());
  if (!have_holds_) latch_holds(state, dyn);
  update_modes(state, dyn);
  update_toe_tips(state, dyn);
  update_front_rows(state);
  update_unload_limits(dyn);
  set_contacts(out);
  bound_foot_forces(state, out);
  balance(state, dyn, out);
  distribute_load(state.time, dyn, out);
  out.motion.clear();
  out.motion.push_back(orientation_goal("pelvis", 0, pelvis_des_, p_.pelvis));
  out.motion.push_back(orientation_goal("chest", chest_link_, chest_des_, p_.chest));
  add_foot_tasks(state.time, out);
  add_toe_limit_tasks(state, out);
  set_posture(state, dyn, out);
  set_passive_toes(state, out);
  set_regularisation(dyn.nv(), dyn, out);
}

// The feet stay where they were on the first tick.
void WalkingLayer::latch_holds(const RobotStateInput& state, const RobotDynamics& dyn) {
  for (int s = 0; s < 2; ++s) {
    foot_hold_[s] = dyn.link_pose(model_.foot_link[s]);
    if (model_.toe_link[s] >= 0) toe_hold_[s] = dyn.link_pose(model_.toe_link[s]);
    feet_[s].reset();
    knees_[s].reset(KneeState::Straight, state.time);
  }
  have_holds_ = true;
}

void WalkingLayer::update_modes(const RobotStateInput& state, const RobotDynamics& dyn) {
  const double t = state.time;
  const bool walking = have_command_ && command_.walking();
  status_.walking = walking;
  static const WalkingCommand standing;  // without a plan both feet support
  WalkingCommand cmd = walking ? command_ : standing;
  if (!p_.toe_off.enabled) cmd.toe_off[0] = cmd.toe_off[1] = false;
  FootEvents ev[2];
  for (int side = 0; side < 2; ++side) {
    const bool contact = state.foot_contact[side] || state.toe_contact[side];
    // Toe-off waits for the last tick's desired CMP to reach this foot's pivot line.
    const Eigen::Vector3d cmp(last_cmp_.x(), last_cmp_.y(), 0.0);
    const bool other_loaded = state.vertical_load(1 - side) >= p_.toe_off.min_other_load * mass_ * p_.gravity;
    const bool ready =
        other_loaded && (foot_hold_[side].inverse() * cmp).x() >= pivot_x_[side] - p_.toe_off.cmp_distance;
    ev[side] = feet_[side].update(side, cmd, contact, ready, t);
    if (ev[side].liftoff) {
      const Eigen::Isometry3d X = dyn.link_pose(model_.foot_link[side]);
      liftoff_dp_[side] = X.translation() - cmd.swing.pose.translation();
      liftoff_drot_[side] = rotation_log(X.linear() * cmd.swing.pose.linear().transpose());
    }
    if (ev[side].touchdown) {  // hold the foot where it landed
      touchdown_time_[side] = t;
      foot_hold_[side] = dyn.link_pose(model_.foot_link[side]);
      if (model_.toe_link[side] >= 0) toe_hold_[side] = dyn.link_pose(model_.toe_link[side]);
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
    status_.foot_mode[side] = feet_[side].mode();
    status_.knee_state[side] = k.state();
  }
}

// Which sole points may push: the whole sole in support, the toe link (toe
// model) or the front edge (flat foot) in toe-off, none in the air.
void WalkingLayer::set_contacts(WholeBodyCommand& out) const {
  out.contacts.resize(model_.contacts.size());
  for (size_t i = 0; i < model_.contacts.size(); ++i) {
    const model::ContactPoint& c = model_.contacts[i];
    ContactCommand& cc = out.contacts[i];
    switch (feet_[c.foot].mode()) {
      case FootMode::Support: cc.active = true; break;
      case FootMode::ToeOff:
        if (!model_.has_toes())
          cc.active = on_front_edge(i);
        else if (on_toe_tip_[c.foot])
          cc.active = c.on_toe && c.sole_point().x() > toe_tip_[c.foot].x() - 1e-6;
        else
          cc.active = c.on_toe || (front_row_keep_[c.foot] > 0.0 && in_front_row(i));
        break;
      case FootMode::Swing:
      case FootMode::Landing: cc.active = false; break;
    }
    cc.rho_min = p_.rho_min;
    cc.rho_max = std::numeric_limits<double>::infinity();
    cc.rho_weight = p_.w_rho;
  }
}

}  // namespace hallux::controller
