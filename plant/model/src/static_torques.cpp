#include "hallux/model/static_torques.hpp"

#include "hallux/model/kinematics.hpp"
#include "hallux/model/standing_pose.hpp"

namespace hallux::model {

Eigen::VectorXd static_standing_torques(const RobotModel& model, const RobotPose& pose, double gravity) {
  const auto X = forward_kinematics(model, pose.base, pose.q);
  const Eigen::Vector3d com = centre_of_mass(model, X);
  const double weight = model.total_mass() * gravity;
  // Split the weight between the feet by the lever rule along the line
  // joining the sole centres.
  Eigen::Vector3d sole[2];
  for (int s = 0; s < 2; ++s) sole[s] = X[model.foot_link[s]] * sole_centre_in_foot(model, s);
  const Eigen::Vector2d d = (sole[1] - sole[0]).head<2>();
  const double t = std::clamp(d.dot((com - sole[0]).head<2>()) / d.squaredNorm(), 0.0, 1.0);
  const double share[2] = {(1.0 - t) * weight, t * weight};

  // Wrench (moment about the world origin, force) pushed down each subtree.
  std::vector<Eigen::Vector3d> force(model.links.size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> moment(model.links.size(), Eigen::Vector3d::Zero());
  for (size_t l = 0; l < model.links.size(); ++l) {
    const Eigen::Vector3d f(0, 0, -model.links[l].inertial.mass * gravity);
    force[l] = f;
    moment[l] = (X[l] * model.links[l].inertial.com).cross(f);
  }
  for (int s = 0; s < 2; ++s) {
    const Eigen::Vector3d f(0, 0, share[s]);
    force[model.foot_link[s]] += f;
    moment[model.foot_link[s]] += sole[s].cross(f);
  }
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.num_joints());
  // Children after parents: accumulate leaves upwards.
  for (int j = model.num_joints() - 1; j >= 0; --j) {
    const Joint& joint = model.joints[j];
    const int c = joint.child_link;
    const Eigen::Isometry3d J = X[joint.parent_link] * joint.origin;
    const Eigen::Vector3d axis = J.linear() * joint.axis;
    const Eigen::Vector3d m_about_joint = moment[c] - J.translation().cross(force[c]);
    tau[j] = -axis.dot(m_about_joint);  // the joint balances the external load on its subtree
    force[joint.parent_link] += force[c];
    moment[joint.parent_link] += moment[c];
  }
  return tau;
}

}  // namespace hallux::model
