#include "hallux/planner/cmp_waypoints.hpp"

#include <algorithm>
#include <limits>

#include "hallux/model/kinematics.hpp"
#include "hallux/model/standing_pose.hpp"

namespace hallux::planner {
namespace {

// The foot link's sole box (x extent and half width, foot frame), if any.
bool sole_box(const model::RobotModel& m, int link, double* x0, double* x1, double* half_width) {
  for (const model::Geometry& g : m.links[link].collisions) {
    if (g.type != model::GeometryType::Box || g.name != "sole") continue;
    const Eigen::Vector3d c = g.origin.translation();
    *x0 = c.x() - 0.5 * g.size.x();
    *x1 = c.x() + 0.5 * g.size.x();
    *half_width = 0.5 * g.size.y();
    return true;
  }
  return false;
}

FootCmpOffsets with_foot_frame(FootCmpOffsets o, const Eigen::Vector3d& centre) {
  o.entry_in_foot = centre + Eigen::Vector3d(o.entry.x(), o.entry.y(), 0.0);
  o.exit_in_foot = centre + Eigen::Vector3d(o.exit.x(), o.exit.y(), 0.0);
  return o;
}

}  // namespace

FootCmpOffsets compute_cmp_offsets(const model::RobotModel& m, int side, double toe_fraction) {
  // Everything in the foot link frame at toe angle 0, then relative to the sole centre.
  const auto X = model::forward_kinematics(m, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(m.num_joints()));
  const Eigen::Isometry3d foot_inv = X[m.foot_link[side]].inverse();
  const Eigen::Vector3d centre = model::sole_centre_in_foot(m, side);

  // The support polygon of the sole contact points (toe link included).
  Eigen::Vector3d heel_sum = Eigen::Vector3d::Zero();
  int heel_n = 0, n = 0;
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min, y_half = 0.0;
  for (const model::ContactPoint& c : m.contacts) {
    if (c.foot != side) continue;
    const Eigen::Vector3d p = foot_inv * (X[c.link] * c.sole_point());
    x_min = std::min(x_min, p.x());
    x_max = std::max(x_max, p.x());
    y_half = std::max(y_half, std::abs(p.y() - centre.y()));
    ++n;
    if (!c.on_toe) {
      heel_sum += p;
      ++heel_n;
    }
  }
  if (n == 0 || heel_n == 0)
    throw model::ModelError(m.source + ": foot '" + m.links[m.foot_link[side]].name +
                            "' has no sole_contact_* spheres; the planner places its CMPs from them");

  FootCmpOffsets out;
  out.sole_back = x_min - centre.x();
  out.sole_front = x_max - centre.x();
  out.sole_half_width = y_half;
  if (m.has_toes()) {
    // The toe link frame is the toe joint frame, so its origin lies on the axis.
    const Eigen::Vector3d axis = foot_inv * X[m.toe_link[side]].translation();
    out.entry = Eigen::Vector2d(heel_sum.x() / heel_n - centre.x(), 0.0);
    out.exit = Eigen::Vector2d(axis.x() - centre.x(), 0.0);
    return with_foot_frame(out, centre);
  }
  // Flat foot: split its sole where the toe model splits it.  The sole box is
  // the foot's real length; the contact points sit a few mm inside it.
  double x0 = x_min, x1 = x_max, hw = y_half;
  sole_box(m, m.foot_link[side], &x0, &x1, &hw);
  const double split = x0 + (1.0 - toe_fraction) * (x1 - x0);
  out.entry = Eigen::Vector2d(0.5 * (x0 + split) - centre.x(), 0.0);
  out.exit = Eigen::Vector2d(split - centre.x(), 0.0);
  return with_foot_frame(out, centre);
}

}  // namespace hallux::planner
