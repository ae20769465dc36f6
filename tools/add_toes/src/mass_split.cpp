#include "hallux/toes/mass_split.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hallux::toes {

Eigen::Matrix3d second_moment(const Eigen::Matrix3d& inertia) {
  return 0.5 * inertia.trace() * Eigen::Matrix3d::Identity() - inertia;
}

Eigen::Matrix3d inertia_from_second_moment(const Eigen::Matrix3d& second_moment) {
  return second_moment.trace() * Eigen::Matrix3d::Identity() - second_moment;
}

bool is_physical_inertia(const Eigen::Matrix3d& inertia, double tolerance) {
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > tolerance) return false;
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  if (moments.minCoeff() <= 0.0) return false;
  for (int i = 0; i < 3; ++i) {
    if (moments(i) > moments((i + 1) % 3) + moments((i + 2) % 3) + tolerance) return false;
  }
  return true;
}

Eigen::Matrix3d solid_box_inertia(double mass, const Eigen::Vector3d& size) {
  const Eigen::Vector3d sq = size.cwiseProduct(size);
  return (mass / 12.0) *
         Eigen::Vector3d(sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y()).asDiagonal().toDenseMatrix();
}

namespace {

// m d d^T expressed as an inertia (parallel-axis term).
Eigen::Matrix3d point_second_moment(double mass, const Eigen::Vector3d& d) { return mass * d * d.transpose(); }

MassSplit split_with_toe_mass(const RigidInertia& foot, const AlignedBox& toe_box, double toe_mass) {
  MassSplit s;
  s.toe.mass = toe_mass;
  s.toe.com = foot.com;
  s.toe.com.x() = toe_box.centre().x();
  s.toe.inertia = solid_box_inertia(toe_mass, toe_box.size());

  s.heel.mass = foot.mass - toe_mass;
  s.heel.com = (foot.mass * foot.com - toe_mass * s.toe.com) / s.heel.mass;
  const Eigen::Matrix3d heel_second = second_moment(foot.inertia) - second_moment(s.toe.inertia) -
                                      point_second_moment(toe_mass, s.toe.com - foot.com) -
                                      point_second_moment(s.heel.mass, s.heel.com - foot.com);
  s.heel.inertia = inertia_from_second_moment(heel_second);
  return s;
}

bool heel_is_valid(const RigidInertia& foot, const MassSplit& s, double min_heel_spread) {
  const Eigen::Matrix3d margin = second_moment(s.heel.inertia) - min_heel_spread * min_heel_spread *
                                                                     (s.heel.mass / foot.mass) *
                                                                     second_moment(foot.inertia);
  const double scale = std::max(second_moment(foot.inertia).norm(), 1e-300);
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(margin).eigenvalues().minCoeff() >= -1e-12 * scale &&
         is_physical_inertia(s.heel.inertia);
}

}  // namespace

RigidInertia combine(const RigidInertia& a, const RigidInertia& b) {
  RigidInertia c;
  c.mass = a.mass + b.mass;
  c.com = (a.mass * a.com + b.mass * b.com) / c.mass;
  c.inertia = inertia_from_second_moment(second_moment(a.inertia) + point_second_moment(a.mass, a.com - c.com) +
                                         second_moment(b.inertia) + point_second_moment(b.mass, b.com - c.com));
  return c;
}

MassSplit split_mass(const RigidInertia& foot, const AlignedBox& sole, double split_x, double min_heel_spread) {
  const double length = sole.size().x();
  if (!(split_x > sole.min.x() && split_x < sole.max.x())) {
    throw std::invalid_argument("split x must lie strictly inside the sole box");
  }
  if (!(foot.mass > 0.0) || !is_physical_inertia(foot.inertia)) {
    throw std::invalid_argument("the foot's mass must be positive and its inertia physical");
  }
  AlignedBox toe_box = sole;
  toe_box.min.x() = split_x;
  const double nominal = foot.mass * (sole.max.x() - split_x) / length;

  MassSplit best = split_with_toe_mass(foot, toe_box, nominal);
  if (heel_is_valid(foot, best, min_heel_spread)) return best;

  // Bisection between a valid scale (0: massless toe, heel = foot) and an
  // invalid one; it ends on a valid scale whatever the shape of the region.
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (heel_is_valid(foot, split_with_toe_mass(foot, toe_box, mid * nominal), min_heel_spread)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  // Whole grams so the committed figures read cleanly; step down if rounding
  // landed on an invalid value (cannot happen when validity is monotone).
  double grams = std::floor(lo * nominal * 1000.0);
  while (grams > 0.0 && !heel_is_valid(foot, split_with_toe_mass(foot, toe_box, grams / 1000.0), min_heel_spread)) {
    grams -= 1.0;
  }
  const double toe_mass = grams > 0.0 ? grams / 1000.0 : lo * nominal;
  best = split_with_toe_mass(foot, toe_box, toe_mass);
  best.toe_mass_scale = toe_mass / nominal;
  return best;
}

}  // namespace hallux::toes
