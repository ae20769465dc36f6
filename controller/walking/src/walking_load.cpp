// The walking layer's load hand-over between the feet: force bounds that
// unload the foot about to swing and ramp in a foot that has just landed,
// and per-foot force and CoP objectives that split the net contact force as
// the desired CMP asks.
#include <algorithm>
#include <cmath>
#include <limits>

#include "hallux/controller/walking_layer.hpp"
#include "smoothstep.hpp"

namespace hallux::controller {
namespace {

bool in_contact(FootMode m) { return m == FootMode::Support || m == FootMode::ToeOff; }

}  // namespace

// Whether the plan's transfer is moving the load off `side` while the other
// foot stands (never unload the only foot on the ground).
bool WalkingLayer::transfer_unloads(int side) const {
  return status_.walking && command_.support == PlanSupport::Double && command_.unloading_side == side &&
         in_contact(feet_[1 - side].mode());
}

// How far the current transfer has unloaded `side`: 0 loaded .. 1 unloaded.
double WalkingLayer::unload_fraction(int side) const {
  const LoadParameters& l = p_.load;
  if (!l.enabled || command_.transfer_phase < 0.0 || !transfer_unloads(side)) return 0.0;
  const double span = std::max(l.unload_end - l.unload_start, 1e-6);
  const double by_clock = smoothstep((command_.transfer_phase - l.unload_start) / span);
  return std::min(by_clock, unload_limit_[side]);
}

// With the ICP lagging along the step (from the trailing foot's exit CoP to
// the leading foot's entry CoP), the unloading is held at last tick's
// unclamped desired CMP's progress along that line.
void WalkingLayer::update_unload_limits(const RobotDynamics& dyn) {
  const LoadParameters& l = p_.load;
  for (int side = 0; side < 2; ++side) {
    unload_limit_[side] = 1.0;
    if (!l.follow_cmp || !transfer_unloads(side)) continue;
    const Eigen::Vector2d a = cop_reference(side, true, dyn).head<2>();
    const Eigen::Vector2d d = cop_reference(1 - side, false, dyn).head<2>() - a;
    if (d.squaredNorm() < 1e-9) continue;
    const double lag = (status_.icp_reference - status_.icp.icp).dot(d.normalized());
    const double w = smoothstep((lag - l.lag_start) / std::max(l.lag_full - l.lag_start, 1e-6));
    const double progress = std::clamp((last_cmp_ - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    unload_limit_[side] = (1.0 - w) + w * std::min(progress + l.cmp_lead, 1.0);
  }
}

// How far a foot that landed has been ramped in: 0 just landed .. 1 loaded.
double WalkingLayer::ramp_in_fraction(int side, double t) const {
  if (!p_.load.enabled || p_.load.ramp_in_time <= 0.0) return 1.0;
  return smoothstep((t - touchdown_time_[side]) / p_.load.ramp_in_time);
}

// The normal force `side` may carry now, N (infinite when not unloading).
// Only the unloading is a bound: a landing foot bounded below what the
// ground already pushed on it made the QP plan with forces the plant did not
// have, and the touchdown diverged.  A floor keeps the unloaded foot's
// contact in the QP's model until it lifts: with none, its toe link's
// dynamics looked free and the QP's answer flung the foot.
double WalkingLayer::foot_force_bound(int side) const {
  const double scale = std::max(1.0 - unload_fraction(side), p_.load.floor);
  if (!p_.load.enabled || scale >= 1.0) return std::numeric_limits<double>::infinity();
  return scale * p_.load.max_force * mass_ * p_.gravity;
}

// The toe spring's torque past which an unloading toe link pivots on its
// tip: a share of what its force bound can hold at its lever.
double WalkingLayer::toe_tip_threshold(int side) const {
  return p_.load.toe_tip_margin * (foot_force_bound(side) * toe_lever_[side]);
}

// A toe link whose bounded force, pressing at its lever, cannot hold the
// spring's torque flat (N lever < k |theta|) pivots on its tip instead: the
// spring then returns the toe while the foot rolls over the tip.
void WalkingLayer::update_toe_tips(const RobotStateInput& state, const RobotDynamics& dyn) {
  for (int side = 0; side < 2; ++side) {
    const int joint = model_.toe_joint[side];
    if (joint < 0 || feet_[side].mode() != FootMode::ToeOff) {
      on_toe_tip_[side] = false;
      continue;
    }
    if (on_toe_tip_[side] || !p_.load.toe_tip) continue;
    if (state.toe_stiffness * std::abs(state.q[joint]) > toe_tip_threshold(side)) {
      on_toe_tip_[side] = true;
      toe_tip_hold_[side] = dyn.link_pose(model_.toe_link[side]);
    }
  }
}

// Each active point of a foot may carry its share of the foot's bound: a
// basis vector's normal component is 1/sqrt(1 + mu^2).
// A toe-off foot's front row is left out of the split: the toe link alone
// keeps what the tip pivot's threshold assumes it can hold.
void WalkingLayer::bound_foot_forces(const RobotStateInput& state, WholeBodyCommand& out) const {
  if (!p_.load.enabled) return;
  const double per_basis = std::sqrt(1.0 + p_.core.mu * p_.core.mu);
  for (int side = 0; side < 2; ++side) {
    const double force = foot_force_bound(side);
    const bool row = front_row_keep_[side] > 0.0;
    int active = 0;
    for (size_t i = 0; i < model_.contacts.size(); ++i)
      active += model_.contacts[i].foot == side && out.contacts[i].active && !(row && in_front_row(i));
    if (active == 0 || !std::isfinite(force)) continue;
    const double bound = force * per_basis / (kBasisPerContact * active);
    for (size_t i = 0; i < model_.contacts.size(); ++i)
      if (model_.contacts[i].foot == side && out.contacts[i].active) out.contacts[i].rho_max = bound;
  }
  keep_heels_loaded(per_basis, out);
  bound_front_rows(state, per_basis, out);
}

bool WalkingLayer::on_front_edge(size_t contact) const {
  const model::ContactPoint& c = model_.contacts[contact];
  return c.sole_point().x() > front_edge_[c.foot].x() - 1e-6;
}

// The heel part's sole points on its front edge (toe model).
bool WalkingLayer::in_front_row(size_t contact) const {
  return !model_.contacts[contact].on_toe && on_front_edge(contact);
}

void WalkingLayer::update_front_rows(const RobotStateInput& state) {
  const double release = p_.toe_off.front_row_release;
  for (int side = 0; side < 2; ++side) {
    const int joint = model_.toe_joint[side];
    front_row_keep_[side] = 0.0;
    if (!(release > 0.0) || joint < 0 || feet_[side].mode() != FootMode::ToeOff || on_toe_tip_[side]) continue;
    front_row_keep_[side] = 1.0 - smoothstep(std::abs(state.q[joint]) / release);
  }
}

// A toe-off foot's front row carries at most what the plant measures on the
// heel part, and the toe link's share of the foot's bound times what is left
// of the row: the heel's rise lifts the row off the ground.
void WalkingLayer::bound_front_rows(const RobotStateInput& state, double per_basis, WholeBodyCommand& out) const {
  for (int side = 0; side < 2; ++side) {
    if (!(front_row_keep_[side] > 0.0)) continue;
    int row = 0, toe = 0;
    for (size_t i = 0; i < model_.contacts.size(); ++i) {
      if (model_.contacts[i].foot != side || !out.contacts[i].active) continue;
      row += in_front_row(i);
      toe += model_.contacts[i].on_toe;
    }
    if (row == 0 || toe == 0) continue;
    const double share = std::min(foot_force_bound(side), p_.load.max_force * mass_ * p_.gravity) / toe;
    const double measured = std::max(0.0, state.foot_wrench[side][2]) / row;
    const double bound = std::min(front_row_keep_[side] * share, measured) * per_basis / kBasisPerContact;
    for (size_t i = 0; i < model_.contacts.size(); ++i)
      if (model_.contacts[i].foot == side && out.contacts[i].active && in_front_row(i)) out.contacts[i].rho_max = bound;
  }
}

bool WalkingLayer::behind_pivot(size_t contact) const {
  const model::ContactPoint& c = model_.contacts[contact];
  if (model_.toe_link[c.foot] >= 0) return !c.on_toe;
  return c.sole_point().x() < pivot_x_[c.foot] - 1e-6;
}

// The least force on a single-support foot's points behind its pivot line;
// the desired CMP is the last tick's (balance runs after the bounds).
void WalkingLayer::keep_heels_loaded(double per_basis, WholeBodyCommand& out) const {
  const LoadParameters& l = p_.load;
  if (!status_.walking || !(l.heel_share > 0.0)) return;
  for (int side = 0; side < 2; ++side) {
    if (feet_[side].mode() != FootMode::Support || in_contact(feet_[1 - side].mode())) continue;
    const Eigen::Vector3d cmp(last_cmp_.x(), last_cmp_.y(), 0.0);
    const double to_pivot = pivot_x_[side] - (foot_hold_[side].inverse() * cmp).x();
    const double fade = l.heel_release > 0.0 ? std::clamp(to_pivot / l.heel_release, 0.0, 1.0) : 1.0;
    int heel = 0;
    for (size_t i = 0; i < model_.contacts.size(); ++i)
      heel += model_.contacts[i].foot == side && out.contacts[i].active && behind_pivot(i);
    if (heel == 0 || fade <= 0.0) continue;
    const double least = fade * l.heel_share * mass_ * p_.gravity * per_basis / (kBasisPerContact * heel);
    for (size_t i = 0; i < model_.contacts.size(); ++i)
      if (model_.contacts[i].foot == side && out.contacts[i].active && behind_pivot(i))
        out.contacts[i].rho_min = std::min(std::max(out.contacts[i].rho_min, least), out.contacts[i].rho_max);
  }
}

// Where a foot's CoP is wanted in a transfer: the trailing foot's exit (the
// toe link in toe-off, else the toe axis or the flat sole's front edge), the
// leading foot's entry (the heel part's sole centre), on the ground.
Eigen::Vector3d WalkingLayer::cop_reference(int side, bool exit, const RobotDynamics& dyn) const {
  const Eigen::Isometry3d foot = dyn.link_pose(model_.foot_link[side]);
  if (!exit) return foot * heel_centre_[side];
  if (feet_[side].mode() == FootMode::ToeOff && model_.toe_link[side] >= 0)
    return dyn.link_pose(model_.toe_link[side]) * (on_toe_tip_[side] ? toe_tip_[side] : toe_centre_[side]);
  return foot * Eigen::Vector3d(pivot_x_[side], heel_centre_[side].y(), heel_centre_[side].z());
}

// In double support the foot that landed last leads; the other trails.
int WalkingLayer::trailing_foot() const {
  if (status_.walking && command_.unloading_side >= 0) return command_.unloading_side;
  if (touchdown_time_[0] == touchdown_time_[1]) return -1;  // both have stood since the start
  return touchdown_time_[0] < touchdown_time_[1] ? 0 : 1;
}

void WalkingLayer::distribute_load(double t, const RobotDynamics& dyn, WholeBodyCommand& out) {
  size_t goals = 0;
  status_.load_share[0] = status_.load_share[1] = 0.0;
  if (!p_.load.enabled) {
    keep_goals(out, goals);
    return;
  }
  const bool contact[2] = {in_contact(feet_[0].mode()), in_contact(feet_[1].mode())};
  Eigen::Vector3d cop[2];
  const Eigen::Vector2d cmp = status_.icp.cmp;
  if (contact[0] && contact[1]) {
    const int found = trailing_foot();
    const int trailing = found >= 0 ? found : 0, leading = 1 - trailing;
    cop[trailing] = cop_reference(trailing, found >= 0, dyn);
    cop[leading] = cop_reference(leading, false, dyn);
    // The leading foot's share puts the feet's combined CoP at the CMP (along
    // the line between their CoPs); it takes over as the other is unloaded,
    // and a foot that has just landed takes its share over ramp_in_time.
    const Eigen::Vector2d a = cop[trailing].head<2>(), d = cop[leading].head<2>() - a;
    double share = d.squaredNorm() > 1e-9 ? std::clamp((cmp - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.5;
    share = std::min(share, ramp_in_fraction(leading, t));
    share = std::max(share, unload_fraction(trailing));
    status_.load_share[leading] = share;
    status_.load_share[trailing] = 1.0 - share;
  } else {
    for (int side = 0; side < 2; ++side)
      if (contact[side]) {
        status_.load_share[side] = 1.0;
        const double ground = (dyn.link_pose(model_.foot_link[side]) * heel_centre_[side]).z();
        cop[side] = Eigen::Vector3d(cmp.x(), cmp.y(), ground);
      }
  }
  // The net contact force the momentum task asks for.
  const double fz = std::max(out.momentum_rate[5] + mass_ * p_.gravity, 0.1 * mass_ * p_.gravity);
  const Eigen::Vector3d com = status_.com;
  static const char* names[2] = {"left_wrench", "right_wrench"};
  for (int side = 0; side < 2; ++side) {
    if (!contact[side]) continue;
    ContactWrenchGoal& g = next_goal(out, goals);
    g.name = names[side];
    g.points.clear();
    for (size_t i = 0; i < model_.contacts.size(); ++i)
      if (model_.contacts[i].foot == side && out.contacts[i].active) g.points.push_back(static_cast<int>(i));
    if (g.points.empty()) continue;
    // Aimed from the foot's CoP at the CoM, so the feet together make no
    // moment about the CoM and each brakes or pushes as it stands.
    const double height = std::max(com.z() - cop[side].z(), 0.1);
    const double f = status_.load_share[side] * fz;
    g.force = Eigen::Vector3d(f * (com.x() - cop[side].x()) / height, f * (com.y() - cop[side].y()) / height, f);
    g.force_weight = Eigen::Vector3d::Constant(p_.load.force_weight);
    g.cop = cop[side];
    g.cop_weight = p_.load.cop_weight;
    ++goals;
  }
  keep_goals(out, goals);
}

// Goals are refilled in place, and those not needed this tick wait in
// spare_goals_: their point lists keep their storage.
ContactWrenchGoal& WalkingLayer::next_goal(WholeBodyCommand& out, size_t index) {
  if (out.wrench_goals.size() == index) {
    if (spare_goals_.empty()) {
      out.wrench_goals.emplace_back();
    } else {
      out.wrench_goals.push_back(std::move(spare_goals_.back()));
      spare_goals_.pop_back();
    }
  }
  return out.wrench_goals[index];
}

void WalkingLayer::keep_goals(WholeBodyCommand& out, size_t count) {
  while (out.wrench_goals.size() > count) {
    spare_goals_.push_back(std::move(out.wrench_goals.back()));
    out.wrench_goals.pop_back();
  }
}

}  // namespace hallux::controller
