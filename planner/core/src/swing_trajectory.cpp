#include "hallux/planner/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace hallux::planner {

SwingTrajectory::SwingTrajectory(const Foothold& from, const Foothold& to, double height, double duration,
                                 const SwingLanding& landing)
    : from_(from), to_(to), height_(height), duration_(duration), landing_(landing) {
  // Turn the short way round.
  dyaw_ = std::remainder(to.yaw - from.yaw, 2.0 * M_PI);
  // At most a third of the swing goes to the straight descent (faster then).
  if (landing_.speed > 0.0 && landing_.height > 0.0)
    approach_time_ = std::min(landing_.height / landing_.speed, duration_ / 3.0);
}

SwingSample SwingTrajectory::at(double t) const {
  const double T = duration_ - approach_time_;
  if (approach_time_ > 0.0 && t > T) {
    // Straight down onto the foothold.
    const double speed = landing_.height / approach_time_;
    SwingSample out;
    out.position = to_.position + Eigen::Vector3d(0, 0, speed * (duration_ - std::min(t, duration_)));
    out.velocity = Eigen::Vector3d(0, 0, -speed);
    out.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(from_.yaw + dyaw_, Eigen::Vector3d::UnitZ()));
    return out;
  }
  const double u = std::clamp(t / T, 0.0, 1.0);
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  // s and its derivatives in u.
  const double s = 10 * u3 - 15 * u4 + 6 * u5;
  const double ds = 30 * u2 - 60 * u3 + 30 * u4;
  const double dds = 60 * u - 180 * u2 + 120 * u3;
  // Bump b = 64 u^3 (1-u)^3 = 64 (u^3 - 3u^4 + 3u^5 - u^6).
  const double b = 64 * (u3 - 3 * u4 + 3 * u5 - u5 * u);
  const double db = 64 * (3 * u2 - 12 * u3 + 15 * u4 - 6 * u5);
  const double ddb = 64 * (6 * u - 36 * u2 + 60 * u3 - 30 * u4);

  Eigen::Vector3d d = to_.position - from_.position;
  Eigen::Vector3d bump(0, 0, height_ * b), dbump(0, 0, height_ * db), ddbump(0, 0, height_ * ddb);
  if (approach_time_ > 0.0) {
    // End at the approach's start, moving down at its speed: the line aims
    // `height` above the foothold and c(u) = -4u^3 + 7u^4 - 3u^5 (zero
    // value, slope and curvature at 0; value 0, slope 1, curvature 0 at 1)
    // adds the final downward velocity.
    const double speed = landing_.height / approach_time_;
    d.z() += landing_.height;
    const double c = -4 * u3 + 7 * u4 - 3 * u5, dc = -12 * u2 + 28 * u3 - 15 * u4, ddc = -24 * u + 84 * u2 - 60 * u3;
    bump.z() -= speed * T * c, dbump.z() -= speed * T * dc, ddbump.z() -= speed * T * ddc;
  }
  SwingSample out;
  out.position = from_.position + s * d + bump;
  out.velocity = (ds * d + dbump) / T;
  out.acceleration = (dds * d + ddbump) / (T * T);
  out.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(from_.yaw + s * dyaw_, Eigen::Vector3d::UnitZ()));
  out.yaw_rate = ds * dyaw_ / T;
  return out;
}

}  // namespace hallux::planner
