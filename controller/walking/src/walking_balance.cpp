// The walking layer's balance: the ICP reference (the planner's, or the
// middle of the feet when standing) through ICP feedback into a desired CMP
// inside the support polygon, and from it the desired momentum rate.
#include <vector>

#include "hallux/controller/contacts.hpp"
#include "hallux/controller/support_polygon.hpp"
#include "hallux/controller/walking_layer.hpp"

namespace hallux::controller {
namespace {

// The vertical row of the momentum rate (N).
double vertical_momentum_rate(const BalanceSet& set, double mass, double height_ref, const Eigen::Vector3d& com,
                              const Eigen::Vector3d& com_velocity) {
  if (set.hold_height) return mass * (set.kp_height * (height_ref - com.z()) - set.kd_height * com_velocity.z());
  return -mass * set.kd_height * com_velocity.z();  // the knees set the height: only damp its rate
}

}  // namespace

void WalkingLayer::balance(const RobotStateInput& state, const RobotDynamics& dyn, WholeBodyCommand& out) {
  WalkingStatus& st = status_;
  st.com = dyn.com();
  st.com_velocity = dyn.com_velocity();
  st.have_measured_cmp = measured_cmp(state, st.com, 50.0, st.measured_cmp);
  const Vector6 momentum = dyn.centroidal().A * dyn.v();
  const BalanceSet& set = st.walking ? p_.balance.walking : p_.balance.standing;
  std::vector<Eigen::Vector2d>& support_points = support_points_;
  support_points.clear();
  Eigen::Vector2d support_centre = Eigen::Vector2d::Zero();
  double support_height = 0.0;
  int n_centre = 0;
  // A foot being unloaded counts for the CMP ever closer to the other foot,
  // so by the end of the transfer the CMP is where the load can go.
  double unload[2] = {unload_fraction(0), unload_fraction(1)};
  Eigen::Vector2d refuge[2];
  for (int side = 0; side < 2; ++side)
    if (unload[side] > 0.0) refuge[side] = cop_reference(1 - side, false, dyn).head<2>();
  for (size_t i = 0; i < model_.contacts.size(); ++i) {
    if (!out.contacts[i].active) continue;
    const model::ContactPoint& c = model_.contacts[i];
    const Eigen::Isometry3d X = dyn.link_pose(c.link);
    const Eigen::Vector3d local = c.sole_point();
    const Eigen::Vector3d position = contact_point_position(X, local);
    ++n_centre;
    // A toe point in full support can only push as hard as the toe spring
    // holds it: for the CMP it counts between the toe hinge and itself
    // (toe_cmp_share of the way).
    Eigen::Vector2d point = position.head<2>();
    if (c.on_toe && feet_[c.foot].mode() == FootMode::Support)
      point = (X * Eigen::Vector3d(set.toe_cmp_share * local.x(), local.y(), local.z())).head<2>();
    if (unload[c.foot] > 0.0) point += unload[c.foot] * (refuge[c.foot] - point);
    support_points.push_back(point);
    // The standing ICP goes over the mean of the sole points (the standing
    // pose's CoM); over the toe hinges instead, the toe model's feet slipped
    // 2 cm in 10 s.
    support_centre += position.head<2>();
    support_height += position.z();
  }
  if (n_centre > 0) {
    support_centre /= static_cast<double>(n_centre);
    ground_height_ = support_height / n_centre;  // kept through a flight phase
  }
  SupportPolygon& support = support_;
  support.set(support_points);

  IcpReference ref;
  if (st.walking) {
    ref = command_.icp;
    if (ref.com_height <= 0.0) ref.com_height = nominal_com_height_;
  } else {
    ref.icp = support_centre;                               // follows the feet, so a foot's creep is not fought
    ref.com_height = nominal_com_height_ + ground_height_;  // over the ground it stands on (a step, a block)
  }
  ref.ground_height = ground_height_;
  st.icp_reference = ref.icp;
  IcpGains gains;
  gains.k_icp = set.k_icp;
  gains.cmp_margin = p_.balance.cmp_margin;
  gains.k_angular = p_.balance.k_angular;
  st.icp = icp_feedback(st.com, st.com_velocity, momentum.head<3>(), mass_, p_.gravity, ref, support, gains);
  last_cmp_ = st.icp.cmp_unclamped;

  out.momentum_weight << Eigen::Vector3d::Constant(p_.balance.w_angular_momentum),
      Eigen::Vector3d::Constant(set.w_momentum_xy);
  out.momentum_weight[5] = set.w_momentum_z;
  out.momentum_rate = st.icp.hdot_des;
  out.momentum_rate[5] = vertical_momentum_rate(set, mass_, ref.com_height, st.com, st.com_velocity);
}

}  // namespace hallux::controller
