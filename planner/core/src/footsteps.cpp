#include "hallux/planner/footsteps.hpp"

#include <cmath>

#include "hallux/model/kinematics.hpp"
#include "hallux/model/standing_pose.hpp"

namespace hallux::planner {

Eigen::Vector2d Foothold::to_world(const Eigen::Vector2d& local) const {
  return xy() + Eigen::Rotation2Dd(yaw) * local;
}

std::vector<Foothold> footholds_from_pose(const model::RobotModel& model, const model::RobotPose& pose) {
  const auto X = model::forward_kinematics(model, pose.base, pose.q);
  std::vector<Foothold> feet(2);
  for (int side = 0; side < 2; ++side) {
    const Eigen::Isometry3d& foot = X[model.foot_link[side]];
    feet[side].side = side;
    feet[side].position = foot * model::sole_centre_in_foot(model, side);
    const Eigen::Vector3d forward = foot.linear().col(0);
    feet[side].yaw = std::atan2(forward.y(), forward.x());
  }
  return feet;
}

std::vector<Footstep> make_footsteps(const Foothold initial[2], const GaitParameters& p) {
  // Walk along the mean heading of the feet, from the point between them.
  const double heading = std::atan2(std::sin(initial[0].yaw) + std::sin(initial[1].yaw),
                                    std::cos(initial[0].yaw) + std::cos(initial[1].yaw));
  const Eigen::Vector2d forward(std::cos(heading), std::sin(heading)), left(-forward.y(), forward.x());
  const Eigen::Vector3d mid = 0.5 * (initial[0].position + initial[1].position);
  const double width = p.step_width > 0.0 ? p.step_width : (initial[0].xy() - initial[1].xy()).dot(left);
  const double turn = p.turn_deg * M_PI / 180.0;

  std::vector<Footstep> steps;
  // Step i's sole centre: `centre` (the point between the feet) plus half the
  // width to its side, square to `yaw`.
  auto add = [&](int side, const Eigen::Vector2d& centre, double yaw) {
    Footstep s;
    s.foothold.side = side;
    const Eigen::Vector2d across(-std::sin(yaw), std::cos(yaw));
    const Eigen::Vector2d xy = centre + (side == kLeft ? 0.5 : -0.5) * width * (turn == 0.0 ? left : across);
    s.foothold.position = Eigen::Vector3d(xy.x(), xy.y(), mid.z());
    s.foothold.yaw = yaw;
    s.swing_height = p.swing_height;
    s.swing_time = p.swing_time;
    s.transfer_time = steps.empty() ? p.initial_transfer_time : p.transfer_time;
    steps.push_back(s);
  };
  int side = p.first_side;
  Eigen::Vector2d centre = mid.head<2>();
  double yaw = heading;
  for (int i = 0; i < p.steps; ++i, side = other(side)) {
    if (turn == 0.0) {
      // Straight: the closed form, so a straight plan does not collect rounding.
      centre = mid.head<2>() + (i + 1) * p.step_length * forward;
    } else {
      // An arc: each step a chord of step_length turned by half the step's
      // turn, so the centre's heading and the feet's yaw agree at every step.
      const double chord = yaw + 0.5 * turn;
      centre += p.step_length * Eigen::Vector2d(std::cos(chord), std::sin(chord));
      yaw += turn;
    }
    add(side, centre, yaw);
  }
  if (p.closing_step && p.steps > 0) add(side, centre, yaw);
  return steps;
}

Foothold move_with(const Foothold& f, const Foothold& from, const Foothold& to) {
  const double dyaw = to.yaw - from.yaw;
  Foothold out = f;
  out.position.head<2>() = to.xy() + Eigen::Rotation2Dd(dyaw) * (f.xy() - from.xy());
  out.position.z() = f.position.z() + (to.position.z() - from.position.z());
  out.yaw = f.yaw + dyaw;
  return out;
}

}  // namespace hallux::planner
