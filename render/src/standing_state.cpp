#include "hallux/render/standing_state.hpp"

#include <algorithm>
#include <limits>

#include "hallux/model/kinematics.hpp"

namespace hallux::render {

std::map<std::string, double> bent_knee_pose(double knee) {
  // Atlas pitch axes are all +y: hip -k/2, knee +k, ankle -k/2 keeps the
  // shank-thigh triangle symmetric and the sole parallel to the pelvis.
  std::map<std::string, double> q;
  for (const char* side : {"l", "r"}) {
    const std::string s(side);
    q[s + "_leg_hpy"] = -0.5 * knee;
    q[s + "_leg_kny"] = knee;
    q[s + "_leg_aky"] = -0.5 * knee;
  }
  return q;
}

robot_state_t standing_state(const model::RobotModel& model, const std::map<std::string, double>& q_by_name, double x,
                             double y, double time_s) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_joints());
  for (const auto& [name, angle] : q_by_name) {
    const int j = model.find_joint(name);
    if (j >= 0) q[j] = angle;
  }
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(x, y, 0.0);
  auto X = model::forward_kinematics(model, base, q);
  double min_z = std::numeric_limits<double>::max();
  for (const model::ContactPoint& c : model.contacts) min_z = std::min(min_z, (X[c.link] * c.sole_point()).z());
  base.translation().z() = -min_z;
  X = model::forward_kinematics(model, base, q);

  robot_state_t s{};
  s.utime = static_cast<int64_t>(time_s * 1e6);
  s.tick = s.utime / 1000;
  s.model_name = model.name;
  s.num_joints = model.num_joints();
  for (int j = 0; j < model.num_joints(); ++j) {
    s.joint_name.push_back(model.joints[static_cast<size_t>(j)].name);
    s.q.push_back(q[j]);
  }
  s.qd.assign(s.q.size(), 0.0);
  s.tau.assign(s.q.size(), 0.0);
  for (int k = 0; k < 3; ++k) s.base_position[k] = base.translation()[k];
  s.base_orientation[0] = 1.0;
  const Eigen::Vector3d com = model::centre_of_mass(model, X);
  for (int k = 0; k < 3; ++k) s.com[k] = com[k];

  const double fz = 0.5 * model.total_mass() * 9.81;
  for (int side = 0; side < 2; ++side) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    int n = 0;
    for (const model::ContactPoint& c : model.contacts)
      if (c.foot == side && !c.on_toe) {
        centre += X[c.link] * c.sole_point();
        ++n;
      }
    if (n) centre /= n;
    // Force straight up at `centre`; moment about the world origin = p x f.
    double* w = s.foot_wrench[side];
    w[2] = fz;
    w[3] = centre.y() * fz;
    w[4] = -centre.x() * fz;
    s.foot_contact[side] = true;
  }
  return s;
}

}  // namespace hallux::render
