#include "hallux/render/camera.hpp"

#include <cmath>

#include "hallux/render/image.hpp"

namespace hallux::render {
namespace {
constexpr double kPi = 3.14159265358979323846;
double deg(double d) { return d * kPi / 180.0; }

// Azimuth of the eye around the target, measured from +x (in front of a robot
// walking along +x) towards +y.  Side looks from the robot's right (-y), so
// forward motion runs left to right in the picture.
double view_azimuth(View v) {
  switch (v) {
    case View::Side: return -90.0;
    case View::Front: return 0.0;
    case View::ThreeQuarter: return -45.0;
  }
  return -90.0;
}
}  // namespace

View parse_view(const std::string& name) {
  if (name == "side") return View::Side;
  if (name == "front") return View::Front;
  if (name == "three-quarter" || name == "threequarter" || name == "3q") return View::ThreeQuarter;
  throw RenderError("unknown view '" + name + "'; use side, front or three-quarter");
}

const char* view_name(View v) {
  switch (v) {
    case View::Side: return "side";
    case View::Front: return "front";
    case View::ThreeQuarter: return "three-quarter";
  }
  return "side";
}

Camera Camera::looking_at(const CameraParams& p, const Eigen::Vector3d& target, int width, int height) {
  Camera c;
  c.width = width;
  c.height = height;
  c.target = target;
  c.fovy_rad = deg(p.fov_deg);
  const double az = deg(view_azimuth(p.view) + p.azimuth_deg);
  const double el = deg(p.elevation_deg);
  c.eye = target + p.distance * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  return c;
}

Camera Camera::following(const CameraParams& p, const Eigen::Vector3d& pelvis, int width, int height) {
  return looking_at(p, Eigen::Vector3d(pelvis.x(), pelvis.y(), p.target_height), width, height);
}

Eigen::Matrix4d Camera::view_matrix() const {
  // gluLookAt written out: rows are the camera's right, up and back axes.
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.block<1, 3>(0, 0) = s.transpose();
  M.block<1, 3>(1, 0) = u.transpose();
  M.block<1, 3>(2, 0) = -f.transpose();
  M(0, 3) = -s.dot(eye);
  M(1, 3) = -u.dot(eye);
  M(2, 3) = f.dot(eye);
  return M;
}

Eigen::Matrix4d Camera::projection_matrix() const {
  // gluPerspective written out.
  const double aspect = static_cast<double>(width) / height;
  const double f = 1.0 / std::tan(fovy_rad / 2.0);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = f / aspect;
  P(1, 1) = f;
  P(2, 2) = (zfar + znear) / (znear - zfar);
  P(2, 3) = 2.0 * zfar * znear / (znear - zfar);
  P(3, 2) = -1.0;
  return P;
}

Eigen::Vector2d Camera::project(const Eigen::Vector3d& world, double* depth) const {
  const Eigen::Vector4d eye_p = view_matrix() * world.homogeneous();
  const Eigen::Vector4d clip = projection_matrix() * eye_p;
  if (depth) *depth = -eye_p.z();
  const double xn = clip.x() / clip.w(), yn = clip.y() / clip.w();
  // GL's window y grows upwards; the image's grows downwards.
  return Eigen::Vector2d((xn + 1.0) * 0.5 * width, (1.0 - yn) * 0.5 * height);
}

}  // namespace hallux::render
