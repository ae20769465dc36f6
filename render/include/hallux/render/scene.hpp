#pragma once
// The parts of a frame that are not overlays: camera set-up and lights, the
// ground with a world-fixed grid (so walking shows as the grid sliding by),
// the robot, and its planar shadow (which makes "feet on the ground" visible).

#include <Eigen/Geometry>
#include <vector>

#include "hallux/model/robot_model.hpp"
#include "hallux/render/camera.hpp"
#include "hallux/render/colors.hpp"
#include "hallux/render/robot_drawables.hpp"
#include "hallux/terrain/terrain.hpp"

namespace hallux::render {

// One robot to draw: its link poses (world) and how much to fade it toward
// the sky colour (0 = full colour; filmstrip ghosts use more).
struct RobotPose {
  std::vector<Eigen::Isometry3d> links;
  float fade = 0.0f;
};

// Clears, loads the camera's matrices and places the lights.
void begin_frame(const Camera& camera);
// The terrain around `centre` (x, y): the ground z = 0 and the tops of its
// boxes with grid lines every `spacing` m, and the walls between heights.
void draw_ground(const Eigen::Vector3d& centre, const terrain::Terrain& terrain = {}, double half_extent = 12.0,
                 double spacing = 0.5);
// The robot lit, toe links (model.toe_link) in the toe colour.
void draw_robot(const model::RobotModel& model, const RobotDrawables& drawables, const RobotPose& pose);
// Its shadow on the plane z = ground from the key light; draw after the
// ground and before ground overlays.  Uses the stencil buffer so overlapping
// parts darken once.
void draw_shadow(const model::RobotModel& model, const RobotDrawables& drawables, const RobotPose& pose,
                 double ground = 0.0);
// A short black line along each joint axis at the joint (for --joint-axes).
void draw_joint_axes(const model::RobotModel& model, const RobotPose& pose, double length = 0.12);

}  // namespace hallux::render
