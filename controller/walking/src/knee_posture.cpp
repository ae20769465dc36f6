// The walking layer's privileged posture: the nominal standing posture, with
// each knee's target from its state machine while walking (paper eq. 5-6),
// rate-limited, and the hip and ankle pitch asked to follow the knee.
#include <algorithm>

#include "hallux/controller/walking_layer.hpp"

namespace hallux::controller {

void WalkingLayer::set_posture(const RobotStateInput& state, const RobotDynamics& dyn, WholeBodyCommand& out) {
  const int nj = model_.num_joints();
  PrivilegedPosture& p = out.posture;
  p.q = nominal_.q;
  p.kp = Eigen::VectorXd::Constant(nj, p_.posture.kp);
  p.kd = Eigen::VectorXd::Constant(nj, p_.posture.kd);
  p.weight = Eigen::VectorXd::Constant(dyn.nv(), p_.posture.weight);
  const double dt =
      last_tick_ >= 0 ? std::max(0.0, static_cast<double>(state.tick - last_tick_) * state.tick_period) : 0.0;
  last_tick_ = state.tick;
  // No extra while standing: its buffer waits in extra_store_ (swapped, never freed).
  if (!status_.walking) {
    if (p.extra.size() != 0) p.extra.swap(extra_store_);
    for (int s = 0; s < 2; ++s) {
      if (knee_joint_[s] < 0) continue;
      knee_target_[s] = state.q[knee_joint_[s]];  // a walk starts from where the knee is
      status_.knee_desired[s] = p.q[knee_joint_[s]];
    }
    return;
  }
  const KneeParameters& kp = p_.knee;
  if (p.extra.size() == 0) p.extra.swap(extra_store_);
  p.extra.setZero(dyn.nv());
  for (int s = 0; s < 2; ++s) {
    const int k = knee_joint_[s];
    if (k < 0) continue;
    const KneeState ks = knees_[s].state();
    const bool straight = ks == KneeState::Straight || ks == KneeState::Straighten;
    double target = knees_[s].desired_knee();
    // Bending a knee whose foot is flat on the ground only drops the pelvis:
    // the Bent knee waits until the foot rolls onto its toes or lifts.
    if (feet_[s].mode() == FootMode::Support) target = std::min(target, kp.states.knee[2]);
    target = std::max(target, model_.joints[k].lower + kp.limit_margin);
    const int toe = model_.toe_joint[s];
    if (feet_[s].mode() == FootMode::ToeOff && toe >= 0 &&
        state.q[toe] < -toe_angle_bound(s, mass_ * p_.gravity, state.toe_stiffness))
      target = std::min(target, knee_target_[s]);  // the heel has risen far enough
    const double step = kp.target_rate * dt;
    knee_target_[s] += std::clamp(target - knee_target_[s], -step, step);
    p.q[k] = knee_target_[s];
    p.kp[k] = straight ? kp.kp_straight : kp.kp_bent;
    p.kd[k] = straight ? kp.kd_straight : kp.kd_bent;
    p.weight[dyn.joint_v(k)] = kp.weight;
    const double a_knee = p.kp[k] * (p.q[k] - state.q[k]) - p.kd[k] * state.qd[k];
    for (int j : {hip_pitch_joint_[s], ankle_pitch_joint_[s]})
      if (j >= 0) p.extra[dyn.joint_v(j)] = kp.coupling * a_knee;
    status_.knee_desired[s] = p.q[k];
  }
}

}  // namespace hallux::controller
