#pragma once
// The measured state the controller works from, and its decoding from
// robot_state_t (joints matched by name, so message order does not matter).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "hallux/model/robot_model.hpp"

namespace hallux {
class robot_state_t;
}

namespace hallux::controller {

struct RobotStateInput {
  long long tick = 0;
  double tick_period = 1e-3;  // s of simulated time per tick
  double time = 0.0;          // s, tick * tick_period
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  Eigen::Vector3d base_omega = Eigen::Vector3d::Zero();     // world axes
  Eigen::Vector3d base_velocity = Eigen::Vector3d::Zero();  // pelvis origin, world axes
  Eigen::VectorXd q, qd;                                    // model joint order
  bool foot_contact[2] = {true, true};
  bool toe_contact[2] = {true, true};
  // Ground wrench on each foot's heel part (sole excluding the toe link):
  // fx fy fz mx my mz, world axes, moment about the world origin.
  Eigen::Matrix<double, 6, 1> foot_wrench[2] = {Eigen::Matrix<double, 6, 1>::Zero(),
                                                Eigen::Matrix<double, 6, 1>::Zero()};
  Eigen::Matrix<double, 6, 1> toe_wrench[2] = {Eigen::Matrix<double, 6, 1>::Zero(),
                                               Eigen::Matrix<double, 6, 1>::Zero()};
  // The plant's toe springs, tau = -toe_stiffness q - toe_damping qd.
  double toe_stiffness = 0.0;  // N m/rad
  double toe_damping = 0.0;    // N m s/rad
  double vertical_load(int side) const { return foot_wrench[side][2] + toe_wrench[side][2]; }
};

// The CMP measured by the foot force sensors without the toe links (paper,
// sec. III-B): the point on the ground (z = 0) where the line of the summed
// heel-part force through the CoM meets it.  False when the heel parts carry
// less than `min_fz` N.
bool measured_cmp(const RobotStateInput& state, const Eigen::Vector3d& com, double min_fz, Eigen::Vector2d& cmp);

class StateDecoder {
 public:
  explicit StateDecoder(const model::RobotModel& model) : model_(model) {}
  // False (with `error` naming the problem) for unknown or missing joints,
  // wrong array sizes or non-finite values.
  bool decode(const robot_state_t& msg, RobotStateInput& out, std::string& error);

 private:
  const model::RobotModel& model_;
  std::vector<std::string> names_;  // message order of the last mapping
  std::vector<int> map_;            // message index -> model joint
};

}  // namespace hallux::controller
