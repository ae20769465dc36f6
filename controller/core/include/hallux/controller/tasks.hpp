#pragma once
// Tasks of the whole-body QP, TSID style: each produces weighted rows
// J x_block ~= b over one block of the decision vector x = [vdot; rho].
// Cost of a task: sum_i w_i (J_i x_block - b_i)^2.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "hallux/controller/robot_dynamics.hpp"

namespace hallux::controller {

struct TaskRows {
  std::string name;
  int col = 0;        // first column of x the rows act on
  Eigen::MatrixXd J;  // m x (block width)
  Eigen::VectorXd b;  // m
  Eigen::VectorXd w;  // m, >= 0
  // J is the identity (and left empty): b and w have the block's width.  Lets
  // the formulation add w to H's diagonal instead of forming J'WJ (for the rho
  // block that product alone was a 64^3 GEMM a tick).
  bool identity = false;
  int width() const { return identity ? static_cast<int>(b.size()) : static_cast<int>(J.cols()); }
};

// Angular acceleration of `link` that drives its orientation to R_des:
// alpha = kp log(R_des R') - kd omega;  rows J_w vdot = alpha - Jdot_w v.
TaskRows orientation_task(const std::string& name, const RobotDynamics& dyn, int link, const Eigen::Matrix3d& R_des,
                          double kp, double kd, double weight);

// Spatial acceleration of `link` (origin) following X_des with feed-forward:
// alpha = kp log(R_des R') - kd omega,  a = a_ff + kp (p_des - p) + kd (v_des - v).
// A swing foot on its trajectory.
TaskRows link_pose_task(const std::string& name, const RobotDynamics& dyn, int link, const Eigen::Isometry3d& X_des,
                        const Eigen::Vector3d& v_des, const Eigen::Vector3d& a_ff, double kp, double kd, double weight);

// A point on `link` (link frame) held at `hold` (world) with zero linear
// acceleration, and the link's angular acceleration held to zero about the
// link's own x and z axes (roll and yaw) with its pitch about y left free:
// the paper's toe-off constraint (a point on the toe axis), and the flat
// foot's rotation about the front edge of its sole.
TaskRows pivot_task(const std::string& name, const RobotDynamics& dyn, int link, const Eigen::Vector3d& point,
                    const Eigen::Vector3d& hold, double kp, double kd, double weight);

// Spatial acceleration of `link` (origin) = kp (X_hold - X) - kd * twist: a
// foot in contact held where it landed (X_hold).  In contact the foot cannot
// accelerate, so the position term turns into internal forces that push a
// creeping foot back.
TaskRows still_link_task(const std::string& name, const RobotDynamics& dyn, int link, const Eigen::Isometry3d& hold,
                         double kp, double kd, double weight);

// Centroidal momentum rate A vdot + Adot v = hdot_des (angular; linear).
TaskRows momentum_rate_task(const Matrix6X& A, const Vector6& Adot_v, const Vector6& hdot_des, const Vector6& weights);

// Joint-space privileged acceleration qdd_p = kp (q_nom - q) - kd qd per
// joint (model order), on the joints only (the base part is zero; passive toe
// joints are skipped), plus `extra` (nv, added as is: couplings such as the
// hip and ankle following the knee), projected into the null space N of the
// motion tasks (paper eq. 5-6): rows N vdot = N vdot_p, row weights `weight`
// (nv).  N is nv x nv.
struct PrivilegedPosture {
  Eigen::VectorXd q, kp, kd;  // model joint order
  Eigen::VectorXd extra;      // nv, may be empty
  Eigen::VectorXd weight;     // nv
};
TaskRows privileged_posture_task(const RobotDynamics& dyn, const PrivilegedPosture& target, const Eigen::MatrixXd& N);
// The acceleration itself (nv), before projection, at the dynamics' state.
Eigen::VectorXd privileged_acceleration(const RobotDynamics& dyn, const PrivilegedPosture& target);

// w ||x_block||^2 over `size` variables starting at `col`.
TaskRows regularisation_task(const std::string& name, int col, int size, double weight);

// N = I - J^+ J with a damped pseudo-inverse J^+ = J'(JJ' + lambda^2 I)^-1.
void null_space_projector(const Eigen::MatrixXd& J, double lambda, Eigen::MatrixXd& N);

// Rotation vector of R (axis * angle), the SO(3) log.
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R);

}  // namespace hallux::controller
