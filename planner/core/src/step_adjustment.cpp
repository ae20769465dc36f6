#include "hallux/planner/step_adjustment.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace hallux::planner {

StepAdjustOptions step_adjust_options(const GaitParameters& p) {
  StepAdjustOptions o;
  o.enabled = p.step_adjust;
  o.threshold = p.step_adjust_threshold;
  o.gain = p.step_adjust_gain;
  o.max_shift = p.step_adjust_max;
  o.min_width = p.step_adjust_min_width;
  o.min_time = p.step_adjust_min_time;
  return o;
}

Eigen::Vector2d step_shift(const Foothold& planned, const Foothold& stance, const Eigen::Vector2d& shifted_so_far,
                           const Eigen::Vector2d& error, double seconds_left, double omega,
                           const StepAdjustOptions& o) {
  Eigen::Vector2d total = shifted_so_far + o.gain * std::exp(omega * std::max(seconds_left, 0.0)) * error;
  if (total.norm() > o.max_shift) total *= o.max_shift / total.norm();
  // In the stance foot's frame the foot keeps to its side of the centre line.
  const Eigen::Rotation2Dd to_stance(-stance.yaw);
  const Eigen::Vector2d planned_local = to_stance * (planned.xy() - stance.xy());
  Eigen::Vector2d local = to_stance * (planned.xy() + total - stance.xy());
  const double side = planned.side == kLeft ? 1.0 : -1.0;
  const double bound = std::min(o.min_width, side * planned_local.y());
  if (side * local.y() < bound) {
    local.y() = side * bound;
    total = stance.xy() + Eigen::Rotation2Dd(stance.yaw) * local - planned.xy();
  }
  return total;
}

}  // namespace hallux::planner
