#pragma once
// A pinhole camera that follows the pelvis.  The same matrices are loaded into
// GL and used by project(), so a test (or an overlay) can say exactly where a
// world point lands in the image.

#include <Eigen/Geometry>
#include <string>

namespace hallux::render {

enum class View { Side, Front, ThreeQuarter };

// "side", "front", "three-quarter"; throws RenderError otherwise.
View parse_view(const std::string& name);
const char* view_name(View v);

struct CameraParams {
  View view = View::Side;
  double distance = 4.0;        // m, eye to target
  double elevation_deg = 12.0;  // above the horizontal
  double azimuth_deg = 0.0;     // added to the view's own azimuth
  double fov_deg = 40.0;        // vertical field of view
  // The target is the pelvis in x and y but a fixed height, so a bobbing
  // pelvis does not shake the ground in the picture.
  double target_height = 0.85;  // m
};

struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d(0, -4, 1);
  Eigen::Vector3d target = Eigen::Vector3d(0, 0, 0.85);
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fovy_rad = 0.7;
  int width = 640, height = 480;
  double znear = 0.05, zfar = 100.0;

  // Looking at `target` from the direction the view and params give.
  static Camera looking_at(const CameraParams& p, const Eigen::Vector3d& target, int width, int height);
  // Following a pelvis at `pelvis` (world).
  static Camera following(const CameraParams& p, const Eigen::Vector3d& pelvis, int width, int height);

  Eigen::Matrix4d view_matrix() const;        // world -> eye (OpenGL convention)
  Eigen::Matrix4d projection_matrix() const;  // eye -> clip
  // Pixel coordinates of a world point: x to the right, y down from the top
  // edge, pixel (i, j) covering [i, i+1) x [j, j+1).  depth < 0 when behind.
  Eigen::Vector2d project(const Eigen::Vector3d& world, double* depth = nullptr) const;
};

}  // namespace hallux::render
