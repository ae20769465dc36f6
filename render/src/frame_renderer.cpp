#include "hallux/render/frame_renderer.hpp"

#include <GL/gl.h>

namespace hallux::render {

FrameRenderer::FrameRenderer(const model::RobotModel& model, MeshMode meshes, MeshLibrary& library, int width,
                             int height)
    : model_(model), context_(width, height), foot_(FootOutline::from_model(model)) {
  drawables_ = std::make_unique<RobotDrawables>(model, meshes, library);
}

Camera FrameRenderer::follow_camera(const std::vector<Eigen::Isometry3d>& links, const RenderOptions& o) {
  return Camera::following(o.camera, links.at(0).translation(), o.width, o.height);
}

Image FrameRenderer::render(const std::vector<Eigen::Isometry3d>& links, const OverlayData* overlays,
                            const RenderOptions& o) {
  RobotPose pose{links, 0.0f};
  return render_scene(follow_camera(links, o), {pose}, overlays, o);
}

Image FrameRenderer::render_scene(const Camera& camera, const std::vector<RobotPose>& robots,
                                  const OverlayData* overlays, const RenderOptions& o) {
  if (camera.width != context_.width() || camera.height != context_.height())
    context_.resize(camera.width, camera.height);
  context_.make_current();
  begin_frame(camera);
  draw_ground(camera.target, terrain_);
  if (o.robot && o.shadow)
    for (const RobotPose& r : robots) {
      const Eigen::Vector3d p = r.links.at(0).translation();
      draw_shadow(model_, *drawables_, r, terrain_.height(p.x(), p.y()));
    }
  if (o.overlays && overlays) draw_ground_overlays(*overlays, foot_, o.overlay);
  if (o.robot)
    for (const RobotPose& r : robots) draw_robot(model_, *drawables_, r);
  if (o.overlays && overlays) {
    draw_grf(*overlays, o.overlay);
    if (o.robot) draw_ground_overlays(*overlays, foot_, o.overlay, /*xray=*/true);
  }
  if (o.joint_axes)
    for (const RobotPose& r : robots) draw_joint_axes(model_, r);
  return context_.read_rgb();
}

}  // namespace hallux::render
