#pragma once
// Shared helpers of the controller tests: model files and random states.

#include <random>
#include <string>

#include "hallux/controller/robot_state_input.hpp"
#include "hallux/model/standing_pose.hpp"

namespace hallux::test {

inline std::string model_file(const std::string& variant) {
  return std::string(HALLUX_SOURCE_DIR) + "/plant/models/atlas_v3_" + variant + ".urdf";
}

// A random but plausible state: the standing posture perturbed, random rates.
inline controller::RobotStateInput random_state(const model::RobotModel& m, std::mt19937& rng, double base_z = 0.9) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  controller::RobotStateInput s;
  s.q.resize(m.num_joints());
  s.qd.resize(m.num_joints());
  for (int j = 0; j < m.num_joints(); ++j) {
    s.q[j] = 0.5 * u(rng);
    s.qd[j] = 2.0 * u(rng);
  }
  const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  s.base.linear() = Eigen::AngleAxisd(0.4 * u(rng), axis).toRotationMatrix();
  s.base.translation() = Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), base_z);
  s.base_omega = Eigen::Vector3d(u(rng), u(rng), u(rng));
  s.base_velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return s;
}

}  // namespace hallux::test
