#pragma once
// What the overlays show, computed from the messages (pure functions, tested
// on their own), and how they are drawn.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "hallux/footstep_plan_t.hpp"
#include "hallux/model/robot_model.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/terrain/terrain.hpp"
#include "hallux/walking_plan_t.hpp"

namespace hallux::render {

constexpr double kGravity = 9.81;

// Centre of pressure on the plane z = h of a wrench in world axes with its
// moment about the world origin: CoP_x = (h f_x - m_y) / f_z, CoP_y =
// (m_x + h f_y) / f_z.  Nothing when f_z is below `min_fz` (no contact).
std::optional<Eigen::Vector2d> centre_of_pressure(const double wrench[6], double min_fz = 10.0, double h = 0.0);
// Measured ICP: xi = c + c_dot / omega, omega = sqrt(g / c_z).
std::optional<Eigen::Vector2d> measured_icp(const robot_state_t& s, double g = kGravity);
// CoP of the net wrench (both feet and toes) = measured CMP under the usual
// zero-moment-about-the-CoM assumption.
std::optional<Eigen::Vector2d> measured_cop(const robot_state_t& s);

struct GrfArrow {
  Eigen::Vector3d origin;  // the wrench's CoP on the ground
  Eigen::Vector3d force;   // N, world
  bool toe = false;
};

struct FootOutline {
  // Sole rectangle about the footstep position (the sole centre), sole frame.
  double length = 0.26, width = 0.13;
  // From the model's sole contact spheres (heel part plus toe link).
  static FootOutline from_model(const model::RobotModel& model);
};

struct OverlayData {
  std::optional<Eigen::Vector2d> com;  // ground projection
  std::optional<Eigen::Vector2d> icp, icp_des;
  std::optional<Eigen::Vector2d> cop, cmp_des;
  std::vector<GrfArrow> grf;
  std::vector<footstep_t> footsteps;
  terrain::Terrain ground;  // the markers lie on it
};

// Any of the pointers may be null.  Footsteps come from the walking plan's
// preview, or else from the last footstep plan.  GRF arrows start from
// their CoP on the terrain under it.
OverlayData make_overlays(const robot_state_t* state, const walking_plan_t* plan, const footstep_plan_t* steps,
                          const terrain::Terrain& ground = {});

struct OverlayStyle {
  double grf_scale = 0.0005;  // m of arrow per N
  bool markers = true;        // CoM, ICP, CMP
  bool grf = true;
  bool footsteps = true;
};

// Ground-level items (footsteps, markers): draw before the robot, then once
// more with xray = true after it (faint, through the robot).
void draw_ground_overlays(const OverlayData& d, const FootOutline& foot, const OverlayStyle& s, bool xray = false);
// GRF arrows: draw after the robot (they start under the feet).
void draw_grf(const OverlayData& d, const OverlayStyle& s);

}  // namespace hallux::render
