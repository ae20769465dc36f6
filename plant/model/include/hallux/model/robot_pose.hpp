#pragma once
#include <Eigen/Geometry>

namespace hallux::model {

// Configuration of the floating-base robot: root pose in world plus one
// angle per model joint (model order).
struct RobotPose {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q;
};

}  // namespace hallux::model
