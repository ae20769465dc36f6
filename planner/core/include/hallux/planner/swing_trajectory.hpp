#pragma once
// Swing-foot trajectory of the sole frame from its lift-off foothold to the
// next one.  Horizontal: minimum-jerk quintic s(u) = 10u^3 - 15u^4 + 6u^5
// (zero velocity and acceleration at both ends).  Vertical: the straight line
// in s plus a bump h * 64 u^3 (1 - u)^3, which peaks at exactly h at u = 1/2
// (the apex above the straight line, footstep_t.swing_height) and also has
// zero velocity and acceleration at both ends, so the foot lands flat and
// still.  Yaw follows s.
//
// With a landing approach (speed > 0) the foot instead arrives
// `landing.height` above its foothold early, moving straight down at
// `landing.speed`, and descends at that speed for the rest of the swing: the
// swing's end meets the ground at a set, small speed rather than at the
// bump's ~0.4 m/s a few millimetres above it (contact and tracking put the
// touchdown there), which made a 2.5 BW impact.

#include <Eigen/Geometry>

#include "hallux/planner/footsteps.hpp"

namespace hallux::planner {

struct SwingSample {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  double yaw_rate = 0.0;
};

struct SwingLanding {
  double speed = 0.0;   // m/s downward at the end of the swing; 0 = land at rest
  double height = 0.0;  // m above the foothold where the straight descent starts
};

class SwingTrajectory {
 public:
  SwingTrajectory(const Foothold& from, const Foothold& to, double height, double duration,
                  const SwingLanding& landing = SwingLanding{});
  // t in s since lift-off, clamped to [0, duration].
  SwingSample at(double t) const;
  double duration() const { return duration_; }

 private:
  Foothold from_, to_;
  double height_, duration_, dyaw_;
  SwingLanding landing_;
  double approach_time_ = 0.0;  // s of straight descent at the end
};

}  // namespace hallux::planner
