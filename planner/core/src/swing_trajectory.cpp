#include "hallux/planner/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace hallux::planner {

SwingTrajectory::SwingTrajectory(const Foothold& from, const Foothold& to, double height, double duration)
    : from_(from), to_(to), height_(height), duration_(duration) {
  // Turn the short way round.
  dyaw_ = std::remainder(to.yaw - from.yaw, 2.0 * M_PI);
}

SwingSample SwingTrajectory::at(double t) const {
  const double T = duration_, u = std::clamp(t / T, 0.0, 1.0);
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  // s and its derivatives in u.
  const double s = 10 * u3 - 15 * u4 + 6 * u5;
  const double ds = 30 * u2 - 60 * u3 + 30 * u4;
  const double dds = 60 * u - 180 * u2 + 120 * u3;
  // Bump b = 64 u^3 (1-u)^3 = 64 (u^3 - 3u^4 + 3u^5 - u^6).
  const double b = 64 * (u3 - 3 * u4 + 3 * u5 - u5 * u);
  const double db = 64 * (3 * u2 - 12 * u3 + 15 * u4 - 6 * u5);
  const double ddb = 64 * (6 * u - 36 * u2 + 60 * u3 - 30 * u4);

  const Eigen::Vector3d d = to_.position - from_.position;
  SwingSample out;
  out.position = from_.position + s * d + Eigen::Vector3d(0, 0, height_ * b);
  out.velocity = (ds * d + Eigen::Vector3d(0, 0, height_ * db)) / T;
  out.acceleration = (dds * d + Eigen::Vector3d(0, 0, height_ * ddb)) / (T * T);
  out.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(from_.yaw + s * dyaw_, Eigen::Vector3d::UnitZ()));
  out.yaw_rate = ds * dyaw_ / T;
  return out;
}

}  // namespace hallux::planner
