#pragma once
// The standing posture (solved on the plane z = 0) moved onto the terrain:
// raised by the highest ground under the sole points, so a robot that starts
// on a block stands on it.

#include "hallux/model/robot_model.hpp"
#include "hallux/model/robot_pose.hpp"
#include "hallux/terrain/terrain.hpp"

namespace hallux::plant {

model::RobotPose standing_on_terrain(const model::RobotModel& model, model::RobotPose pose,
                                     const terrain::Terrain& terrain);

}  // namespace hallux::plant
