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

// Scratch of the task builders below: sized on first use, reused after, so
// building a task allocates nothing once its shape has been seen.
struct TaskScratch {
  Matrix6X J;              // a frame Jacobian away from the link origin
  Eigen::RowVectorXd row;  // one product row
  Eigen::VectorXd a;       // the privileged acceleration
};

// Each builder writes `t` in place (its buffers kept when the shape is unchanged).

// Angular acceleration of `link` that drives its orientation to R_des:
// alpha = kp log(R_des R') - kd omega;  rows J_w vdot = alpha - Jdot_w v.
void orientation_task(const std::string& name, const RobotDynamics& dyn, int link, const Eigen::Matrix3d& R_des,
                      double kp, double kd, double weight, TaskRows& t);

// Spatial acceleration of `link` (origin) following X_des with feed-forward:
// alpha = kp log(R_des R') - kd omega,  a = a_ff + kp (p_des - p) + kd (v_des - v).
// A swing foot on its trajectory.
void link_pose_task(const std::string& name, const RobotDynamics& dyn, int link, const Eigen::Isometry3d& X_des,
                    const Eigen::Vector3d& v_des, const Eigen::Vector3d& a_ff, double kp, double kd, double weight,
                    TaskRows& t);

// A point on `link` (link frame) held at `hold` (world) with zero linear
// acceleration, and the link's angular acceleration held to zero about the
// link's own x and z axes (roll and yaw) with its pitch about y left free:
// the paper's toe-off constraint (a point on the toe axis), and the flat
// foot's rotation about the front edge of its sole.
void pivot_task(const std::string& name, const RobotDynamics& dyn, int link, const Eigen::Vector3d& point,
                const Eigen::Vector3d& hold, double kp, double kd, double weight, TaskScratch& scratch, TaskRows& t);

// Centroidal momentum rate A vdot + Adot v = hdot_des (angular; linear).
void momentum_rate_task(const Matrix6X& A, const Vector6& Adot_v, const Vector6& hdot_des, const Vector6& weights,
                        TaskRows& t);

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
void privileged_posture_task(const RobotDynamics& dyn, const PrivilegedPosture& target, const Eigen::MatrixXd& N,
                             TaskScratch& scratch, TaskRows& t);
// The acceleration itself (nv), before projection, at the dynamics' state.
void privileged_acceleration(const RobotDynamics& dyn, const PrivilegedPosture& target, Eigen::VectorXd& a);

// w ||x_block||^2 over `size` variables starting at `col`.
void regularisation_task(const std::string& name, int col, int size, double weight, TaskRows& t);

// Scratch of null_space_projector, sized once for up to `max_rows` task rows.
class NullSpaceWorkspace {
 public:
  void reserve(int max_rows, int cols);
  // N = I - J^+ J with a damped pseudo-inverse J^+ = J'(JJ' + lambda^2 I)^-1,
  // J the first `rows` rows of the stacked task Jacobian (rows() x cols).
  void projector(int rows, double lambda, Eigen::MatrixXd& N);
  // The stacked task Jacobian's storage: `rows` x cols, packed like a MatrixXd.
  Eigen::Map<Eigen::MatrixXd, Eigen::Aligned16> J(int rows);

 private:
  int max_rows_ = 0, cols_ = 0;
  Eigen::VectorXd J_, G_, B_;  // storage of the packed matrices
};

// Rotation vector of R (axis * angle), the SO(3) log.
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R);

}  // namespace hallux::controller
