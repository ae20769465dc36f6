#include "hallux/plant/terrain_start.hpp"

#include <algorithm>
#include <limits>

#include "hallux/model/kinematics.hpp"

namespace hallux::plant {

model::RobotPose standing_on_terrain(const model::RobotModel& model, model::RobotPose pose,
                                     const terrain::Terrain& terrain) {
  if (terrain.flat()) return pose;
  const auto X = model::forward_kinematics(model, pose.base, pose.q);
  double lift = -std::numeric_limits<double>::infinity();
  for (const model::ContactPoint& c : model.contacts) {
    const Eigen::Vector3d p = X[c.link] * c.sole_point();
    lift = std::max(lift, terrain.height(p.x(), p.y()));
  }
  if (model.contacts.empty()) lift = terrain.height(pose.base.translation().x(), pose.base.translation().y());
  pose.base.translation().z() += lift;
  return pose;
}

}  // namespace hallux::plant
