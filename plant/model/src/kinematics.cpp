#include "hallux/model/kinematics.hpp"

namespace hallux::model {

std::vector<Eigen::Isometry3d> forward_kinematics(const RobotModel& model, const Eigen::Isometry3d& base,
                                                  const Eigen::VectorXd& q) {
  std::vector<Eigen::Isometry3d> X(model.links.size(), base);
  // joints are stored parents-first, so one pass suffices
  for (size_t i = 0; i < model.joints.size(); ++i) {
    const Joint& j = model.joints[i];
    X[j.child_link] =
        X[j.parent_link] * j.origin * Eigen::Isometry3d(Eigen::AngleAxisd(q[static_cast<Eigen::Index>(i)], j.axis));
  }
  return X;
}

Eigen::Vector3d centre_of_mass(const RobotModel& model, const std::vector<Eigen::Isometry3d>& link_poses) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double m = 0.0;
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Inertial& in = model.links[i].inertial;
    c += in.mass * (link_poses[i] * in.com);
    m += in.mass;
  }
  return c / m;
}

}  // namespace hallux::model
