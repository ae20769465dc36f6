#pragma once
// Instantaneous capture point (ICP) feedback: from the CoM state and an ICP
// reference to a desired CMP inside the support polygon and the desired
// centroidal momentum rate.

#include <Eigen/Core>

#include "hallux/controller/robot_dynamics.hpp"
#include "hallux/controller/support_polygon.hpp"

namespace hallux::controller {

struct IcpGains {
  double k_icp = 2.0;        // 1: r_cmp = xi - xi_dot_ref/omega + k_icp (xi - xi_ref)
  double cmp_margin = 0.01;  // m kept inside the support polygon's edge
  double k_angular = 5.0;    // 1/s: angular momentum rate = -k_angular L
};

struct IcpReference {
  Eigen::Vector2d icp = Eigen::Vector2d::Zero();
  Eigen::Vector2d icp_velocity = Eigen::Vector2d::Zero();
  double com_height = 0.0;     // CoM height (world z), m: the height reference
  double ground_height = 0.0;  // world z of the ground the feet stand on (the CMP's plane), m
};

struct IcpFeedbackResult {
  double omega = 0.0;
  Eigen::Vector2d icp = Eigen::Vector2d::Zero();
  Eigen::Vector2d cmp_unclamped = Eigen::Vector2d::Zero();
  Eigen::Vector2d cmp = Eigen::Vector2d::Zero();
  Vector6 hdot_des = Vector6::Zero();  // angular (about CoM); linear, horizontal only (the caller sets z)
};

// com, com_velocity: world; L: angular momentum about the CoM; the pendulum's
// height is the CoM's above ref.ground_height.
// The vertical momentum rate is the caller's (balance.hpp).
IcpFeedbackResult icp_feedback(const Eigen::Vector3d& com, const Eigen::Vector3d& com_velocity,
                               const Eigen::Vector3d& L, double mass, double gravity, const IcpReference& ref,
                               const SupportPolygon& support, const IcpGains& gains);

}  // namespace hallux::controller
