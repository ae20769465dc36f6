#pragma once
// Instantaneous capture point (ICP) feedback: from the CoM state and an ICP
// reference to a desired CMP inside the support polygon and the desired
// centroidal momentum rate.

#include <Eigen/Core>

#include "hallux/controller/robot_dynamics.hpp"
#include "hallux/controller/support_polygon.hpp"

namespace hallux::controller {

struct IcpGains {
  // r_cmp = xi - xi_dot_ref/omega + k_icp (xi - xi_ref): the ICP error decays
  // at omega * k_icp.  IHMC used 2.5 parallel / 1.5 orthogonal; one gain here
  // (a guess in that range, tuned on pushes).
  double k_icp = 2.0;
  double k_icp_walking = 2.5;      // IHMC's parallel gain; 2.0 lost the ICP after touchdowns with stiff toes
  double cmp_margin = 0.01;        // m kept from the support polygon edge
  double kp_height = 100.0;        // 1/s^2, CoM height PD (a guess)
  double kd_height = 20.0;         // 1/s
  double k_angular = 5.0;          // 1/s, angular momentum rate = -k L (a guess)
};

struct IcpReference {
  Eigen::Vector2d icp = Eigen::Vector2d::Zero();
  Eigen::Vector2d icp_velocity = Eigen::Vector2d::Zero();
  double com_height = 0.0;         // CoM height above the ground, m
};

struct IcpFeedbackResult {
  double omega = 0.0;
  Eigen::Vector2d icp = Eigen::Vector2d::Zero();
  Eigen::Vector2d cmp_unclamped = Eigen::Vector2d::Zero();
  Eigen::Vector2d cmp = Eigen::Vector2d::Zero();
  Vector6 hdot_des = Vector6::Zero();  // angular (about CoM); linear
};

// com, com_velocity: world; L: angular momentum about the CoM; ground at z = 0.
IcpFeedbackResult icp_feedback(const Eigen::Vector3d& com, const Eigen::Vector3d& com_velocity,
                               const Eigen::Vector3d& L, double mass, double gravity, const IcpReference& ref,
                               const SupportPolygon& support, const IcpGains& gains);

}  // namespace hallux::controller
