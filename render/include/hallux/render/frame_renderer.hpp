#pragma once
// One frame, start to finish: camera, ground, shadow, ground overlays, robot,
// GRF arrows, read-back.  Owns the GL context and the robot's display lists.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "hallux/model/robot_model.hpp"
#include "hallux/render/camera.hpp"
#include "hallux/render/gl_context.hpp"
#include "hallux/render/image.hpp"
#include "hallux/render/overlays.hpp"
#include "hallux/render/robot_drawables.hpp"
#include "hallux/render/scene.hpp"

namespace hallux::render {

struct RenderOptions {
  int width = 640, height = 480;
  CameraParams camera;
  bool robot = true;
  bool shadow = true;
  bool overlays = true;
  bool joint_axes = false;
  OverlayStyle overlay;
};

class FrameRenderer {
 public:
  // The model must outlive the renderer.  Throws RenderError (context, meshes).
  FrameRenderer(const model::RobotModel& model, MeshMode meshes, MeshLibrary& library, int width = 640,
                int height = 480);

  // The camera that follows this pose's pelvis (the root link).
  static Camera follow_camera(const std::vector<Eigen::Isometry3d>& links, const RenderOptions& o);

  // One robot seen by the following camera.
  Image render(const std::vector<Eigen::Isometry3d>& links, const OverlayData* overlays, const RenderOptions& o);
  // Any number of robots seen by a given camera (filmstrip overlay).
  Image render_scene(const Camera& camera, const std::vector<RobotPose>& robots, const OverlayData* overlays,
                     const RenderOptions& o);

  // The ground drawn under the robots (flat by default).
  void set_terrain(const terrain::Terrain& terrain) { terrain_ = terrain; }
  const RobotDrawables& drawables() const { return *drawables_; }
  const model::RobotModel& model() const { return model_; }

 private:
  const model::RobotModel& model_;
  GlContext context_;
  std::unique_ptr<RobotDrawables> drawables_;  // after context_: its lists live there
  FootOutline foot_;
  terrain::Terrain terrain_;
};

}  // namespace hallux::render
