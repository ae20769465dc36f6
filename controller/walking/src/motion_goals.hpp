#pragma once
// Short constructors of the core's MotionTask, for the walking layer.

#include <string>

#include "hallux/controller/controller_parameters.hpp"
#include "hallux/controller/whole_body_command.hpp"

namespace hallux::controller {

inline MotionTask orientation_goal(const std::string& name, int link, const Eigen::Matrix3d& R, const TaskGains& g) {
  MotionTask t;
  t.kind = MotionTask::Kind::Orientation;
  t.name = name;
  t.link = link;
  t.target.linear() = R;
  t.kp = g.kp, t.kd = g.kd, t.weight = g.weight;
  return t;
}

// The link origin on `target`, moving at `velocity` with `acceleration` fed forward.
inline MotionTask pose_goal(const std::string& name, int link, const Eigen::Isometry3d& target,
                            const Eigen::Vector3d& velocity, const Eigen::Vector3d& acceleration, double kp, double kd,
                            double weight) {
  MotionTask t;
  t.kind = MotionTask::Kind::Pose;
  t.name = name;
  t.link = link;
  t.target = target;
  t.velocity = velocity;
  t.acceleration = acceleration;
  t.kp = kp, t.kd = kd, t.weight = weight;
  return t;
}

// A link in contact held at `hold`: in contact it cannot accelerate, so the
// position term becomes internal forces that push a creeping foot back.
inline MotionTask still_goal(const std::string& name, int link, const Eigen::Isometry3d& hold, double kp, double kd,
                             double weight) {
  return pose_goal(name, link, hold, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), kp, kd, weight);
}

// A link pivoting about its `point` (link frame), held at `hold` (world):
// the point keeps its place, roll and yaw; the pitch about it is free.
inline MotionTask pivot_goal(const std::string& name, int link, const Eigen::Vector3d& point,
                             const Eigen::Isometry3d& hold, const TaskGains& g) {
  MotionTask t;
  t.kind = MotionTask::Kind::Pivot;
  t.name = name;
  t.link = link;
  t.point = point;
  t.hold = hold * point;
  t.kp = g.kp, t.kd = g.kd, t.weight = g.weight;
  return t;
}

}  // namespace hallux::controller
