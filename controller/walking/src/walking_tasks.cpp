// The walking layer's motion tasks for the feet, the toe-off bound on the toe
// angle, the passive toes and the regularisation weights.
#include <algorithm>

#include "hallux/controller/walking_layer.hpp"
#include "motion_goals.hpp"
#include "smoothstep.hpp"

namespace hallux::controller {

void WalkingLayer::add_foot_tasks(double t, WholeBodyCommand& out) const {
  static const char* foot_names[2] = {"left_foot", "right_foot"};
  static const char* toe_names[2] = {"left_toe", "right_toe"};
  const TaskGains& c = p_.feet.contact;
  const TaskGains& sw = p_.feet.swing;
  for (int s = 0; s < 2; ++s) {
    const int foot = model_.foot_link[s], toe = model_.toe_link[s];
    switch (feet_[s].mode()) {
      case FootMode::Support:
        out.motion.push_back(still_goal(foot_names[s], foot, foot_hold_[s], c.kp, c.kd, c.weight));
        // The toe link on the ground is held by the ground and its spring:
        // pulling it to its touchdown pose fought the foot's hold when the toe
        // had landed bent, so it is only kept from accelerating (kp = 0).
        if (toe >= 0) out.motion.push_back(still_goal(toe_names[s], toe, toe_hold_[s], 0.0, c.kd, c.weight));
        break;
      case FootMode::ToeOff:
        // Toe model: the toe link stays flat where it is, so the point on the
        // toe axis keeps its place, roll and yaw, and the foot's pitch about
        // the axis is free.  Flat foot: the same about the sole's front edge.
        if (toe >= 0 && on_toe_tip_[s])  // ... or, unloading, the toe link pivots on its tip
          out.motion.push_back(pivot_goal(toe_names[s], toe, toe_tip_[s], toe_tip_hold_[s], c));
        else if (toe >= 0)
          out.motion.push_back(still_goal(toe_names[s], toe, toe_hold_[s], 0.0, c.kd, c.weight));
        else
          out.motion.push_back(pivot_goal(foot_names[s], foot, front_edge_[s], foot_hold_[s], c));
        break;
      case FootMode::Swing: {
        // Blend from the lift-off pose onto the plan (smoothstep of the phase).
        const double blend = p_.feet.swing_blend_phase;
        const double keep = blend > 0.0 ? 1.0 - smoothstep(command_.swing_phase / blend) : 0.0;
        Eigen::Isometry3d target = command_.swing.pose;
        target.translation() += keep * liftoff_dp_[s];
        target.linear() = Eigen::AngleAxisd(keep * liftoff_drot_[s].norm(), liftoff_drot_[s].norm() > 1e-12
                                                                                ? liftoff_drot_[s].normalized()
                                                                                : Eigen::Vector3d::UnitZ())
                              .toRotationMatrix() *
                          target.linear();
        const double late = std::clamp(
            (command_.swing_phase - p_.feet.landing_phase) / std::max(1.0 - p_.feet.landing_phase, 1e-6), 0.0, 1.0);
        const double weight =
            sw.weight * (1.0 + (p_.feet.landing_weight_scale - 1.0) * late * late * (3.0 - 2.0 * late));
        out.motion.push_back(pose_goal(foot_names[s], foot, target, command_.swing.velocity,
                                       command_.swing.acceleration, sw.kp, sw.kd, weight));
        break;
      }
      case FootMode::Landing: {
        // Keep descending from the swing's end until the ground is felt.
        Eigen::Isometry3d target = feet_[s].last_swing().pose;
        const Eigen::Vector3d down(0, 0, -p_.feet.modes.landing_speed);
        target.translation() += down * (t - feet_[s].landing_since());
        out.motion.push_back(pose_goal(foot_names[s], foot, target, down, Eigen::Vector3d::Zero(), sw.kp, sw.kd,
                                       sw.weight * p_.feet.landing_weight_scale));
        break;
      }
    }
  }
}

// The toe angle a toe link pressed by `load` (N) can hold flat against the
// spring, k |theta| = load * lever, capped at max_angle.
double WalkingLayer::toe_angle_bound(int side, double load, double stiffness) const {
  return std::min(p_.toe_off.max_angle, load * toe_lever_[side] / std::max(stiffness, 1e-6));
}

// 1 until the toe spring's torque reaches toe_off.limit_fade of the tip
// pivot's threshold (toe_tip_threshold), falling smoothly to 0 at the
// threshold, where the pivot takes over.
double WalkingLayer::toe_limit_fade(int side, const RobotStateInput& state) const {
  const double fade = p_.toe_off.limit_fade;
  if (!(fade < 1.0)) return 1.0;
  const double threshold = toe_tip_threshold(side);
  const double torque = state.toe_stiffness * std::abs(state.q[model_.toe_joint[side]]);
  return 1.0 - smoothstep((torque / threshold - fade) / (1.0 - fade));
}

// 1 at or past the bound, falling smoothly to 0 as the toe angle's gap to
// the bound (gap > 0: inside) grows to toe_off.limit_onset.
double WalkingLayer::toe_limit_onset(double gap) const {
  if (!(gap > 0.0)) return 1.0;
  return 1.0 - smoothstep(gap / p_.toe_off.limit_onset);
}

// 1 at or above toe_off.limit_reference_stiffness, k / reference below.
double WalkingLayer::toe_limit_stiffness_scale(double stiffness) const {
  const double reference = p_.toe_off.limit_reference_stiffness;
  if (!(reference > 0.0) || stiffness >= reference) return 1.0;
  return std::max(stiffness, 0.0) / reference;
}

// One-sided: inside the bound the toe angle is free and emerges from the QP
// and the spring, as in the paper.
void WalkingLayer::add_toe_limit_tasks(const RobotStateInput& state, WholeBodyCommand& out) const {
  const TaskGains& g = p_.toe_off.limit;
  for (int s = 0; s < 2; ++s) {
    const int toe = model_.toe_joint[s];
    if (toe < 0 || feet_[s].mode() != FootMode::ToeOff || on_toe_tip_[s] || !(g.weight > 0.0)) continue;
    const double cap =
        toe_angle_bound(s, p_.toe_off.load_share * std::max(0.0, state.vertical_load(s)), state.toe_stiffness);
    const double q = state.q[toe], qd = state.qd[toe];
    if (q > -cap + p_.toe_off.limit_onset) continue;
    const double gap = q + cap;
    const double weight =
        g.weight * toe_limit_stiffness_scale(state.toe_stiffness) * toe_limit_fade(s, state) * toe_limit_onset(gap);
    if (!(weight > 0.0)) continue;
    MotionTask limit;
    limit.kind = MotionTask::Kind::JointAcceleration;
    limit.name = s == 0 ? "left_toe_limit" : "right_toe_limit";
    limit.joint = toe;
    limit.joint_acceleration = g.kp * (-cap - q) - g.kd * qd;
    if (gap > 0.0) limit.joint_acceleration = -g.kd * qd;  // approaching: damp only
    limit.weight = weight;
    out.motion.push_back(limit);
  }
}

// The toe springs' torques are known to the QP.  In the air the 0.3 kg toe on
// its spring rings at ~730 rad/s, beyond a 1 kHz loop: the QP plans a still
// toe and the spring's release is a disturbance (planning with its true
// 1e5 rad/s^2 at lift-off put 1 kN m of coupling torque on the hip).
void WalkingLayer::set_passive_toes(const RobotStateInput& state, WholeBodyCommand& out) const {
  out.passive.clear();
  for (int s = 0; s < 2; ++s) {
    const int j = model_.toe_joint[s];
    if (j < 0) continue;
    PassiveJointCommand p;
    p.joint = j;
    p.torque = -state.toe_stiffness * state.q[j] - state.toe_damping * state.qd[j];
    const FootMode mode = feet_[s].mode();
    // On its tip the toe link springs back as fast as in the air.
    p.hold_still = mode == FootMode::Swing || mode == FootMode::Landing || on_toe_tip_[s];
    out.passive.push_back(p);
  }
}

void WalkingLayer::set_regularisation(int nv, const RobotDynamics& dyn, WholeBodyCommand& out) const {
  out.vdot_weight = Eigen::VectorXd::Constant(nv, p_.w_vdot);
  for (int s = 0; s < 2; ++s)
    if (model_.toe_joint[s] >= 0) out.vdot_weight[dyn.joint_v(model_.toe_joint[s])] = p_.w_vdot_passive;
}

}  // namespace hallux::controller
