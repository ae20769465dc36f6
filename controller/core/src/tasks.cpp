#include "hallux/controller/tasks.hpp"

#include <Eigen/Cholesky>

namespace hallux::controller {

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

void orientation_task(const std::string& name, const RobotDynamics& dyn, int link, const Eigen::Matrix3d& R_des,
                      double kp, double kd, double weight, TaskRows& t) {
  t.name = name;
  t.col = 0;
  t.identity = false;
  const Matrix6X& J = dyn.origin_jacobian(link);
  const Eigen::Matrix3d R = dyn.link_pose(link).linear();
  const Eigen::Vector3d w = dyn.link_twist(link).head<3>();
  const Eigen::Vector3d alpha = kp * rotation_log(R_des * R.transpose()) - kd * w;
  t.J = J.topRows<3>();
  t.b = alpha - dyn.frame_bias(link, Eigen::Vector3d::Zero()).head<3>();
  t.w.setConstant(3, weight);
}

void link_pose_task(const std::string& name, const RobotDynamics& dyn, int link, const Eigen::Isometry3d& X_des,
                    const Eigen::Vector3d& v_des, const Eigen::Vector3d& a_ff, double kp, double kd, double weight,
                    TaskRows& t) {
  t.name = name;
  t.col = 0;
  t.identity = false;
  t.J = dyn.origin_jacobian(link);
  const Eigen::Isometry3d X = dyn.link_pose(link);
  const Vector6 twist = dyn.link_twist(link);
  Vector6 a;
  a.head<3>() = kp * rotation_log(X_des.linear() * X.linear().transpose()) - kd * twist.head<3>();
  a.tail<3>() = a_ff + kp * (X_des.translation() - X.translation()) + kd * (v_des - twist.tail<3>());
  t.b = a - dyn.frame_bias(link, Eigen::Vector3d::Zero());
  t.w.setConstant(6, weight);
}

void pivot_task(const std::string& name, const RobotDynamics& dyn, int link, const Eigen::Vector3d& point,
                const Eigen::Vector3d& hold, double kp, double kd, double weight, TaskScratch& scratch, TaskRows& t) {
  t.name = name;
  t.col = 0;
  t.identity = false;
  Matrix6X& J = scratch.J;
  dyn.frame_jacobian(link, point, J);
  const Vector6 bias = dyn.frame_bias(link, point);
  const Eigen::Isometry3d X = dyn.link_pose(link);
  const Eigen::Matrix3d R = X.linear();
  const Eigen::Vector3d p = X * point;
  const Eigen::Vector3d w = dyn.link_twist(link).head<3>();
  const Eigen::Vector3d v = dyn.link_twist(link).tail<3>() + w.cross(R * point);
  // Roll and yaw rows in the link's axes; their targets damp the rates only
  // (the orientation about them is whatever the foot had when it lifted).
  // Each row's product goes through a row vector, as Eigen's own temporary did.
  t.J.resize(5, J.cols());
  scratch.row.noalias() = R.col(0).transpose() * J.topRows<3>();
  t.J.row(0) = scratch.row;
  scratch.row.noalias() = R.col(2).transpose() * J.topRows<3>();
  t.J.row(1) = scratch.row;
  t.J.bottomRows<3>() = J.bottomRows<3>();
  t.b.resize(5);
  t.b[0] = -kd * R.col(0).dot(w) - R.col(0).dot(bias.head<3>());
  t.b[1] = -kd * R.col(2).dot(w) - R.col(2).dot(bias.head<3>());
  t.b.tail<3>() = kp * (hold - p) - kd * v - bias.tail<3>();
  t.w.setConstant(5, weight);
}

void momentum_rate_task(const Matrix6X& A, const Vector6& Adot_v, const Vector6& hdot_des, const Vector6& weights,
                        TaskRows& t) {
  t.name = "momentum";
  t.col = 0;
  t.identity = false;
  t.J = A;
  t.b = hdot_des - Adot_v;
  t.w = weights;
}

void privileged_acceleration(const RobotDynamics& dyn, const PrivilegedPosture& target, Eigen::VectorXd& a) {
  const Eigen::VectorXd& q = dyn.q();
  const Eigen::VectorXd& qd = dyn.qd();
  a.setZero(dyn.nv());
  const model::RobotModel& m = dyn.model();
  for (int j = 0; j < m.num_joints(); ++j) {
    if (m.joints[j].is_toe) continue;  // the toe is passive: its motion is the dynamics'
    a[dyn.joint_v(j)] = target.kp[j] * (target.q[j] - q[j]) - target.kd[j] * qd[j];
  }
  if (target.extra.size() == a.size()) a += target.extra;
}

void privileged_posture_task(const RobotDynamics& dyn, const PrivilegedPosture& target, const Eigen::MatrixXd& N,
                             TaskScratch& scratch, TaskRows& t) {
  t.name = "posture";
  t.col = 0;
  t.identity = false;
  // Eq. 6 as rows N vdot = N vdot_p over the whole of v: the base part of
  // vdot_p is zero, and only its component in the motion tasks' null space
  // is asked for.
  t.J = N;
  t.w = target.weight;
  // A passive toe's acceleration is the dynamics' (its EoM row is an
  // equality): no posture row may pull on it (seen: the spring's release at
  // lift-off asks 1e5 rad/s^2 of the 0.3 kg toe, and a posture row on it
  // made the QP move the whole body instead).
  const model::RobotModel& m = dyn.model();
  for (int j = 0; j < m.num_joints(); ++j)
    if (m.joints[j].is_toe) {
      t.J.col(dyn.joint_v(j)).setZero();
      t.w[dyn.joint_v(j)] = 0.0;
    }
  privileged_acceleration(dyn, target, scratch.a);
  t.b.noalias() = t.J * scratch.a;
}

void regularisation_task(const std::string& name, int col, int size, double weight, TaskRows& t) {
  t.name = name;
  t.col = col;
  t.identity = true;
  t.J.resize(0, 0);
  t.b.setZero(size);
  t.w.setConstant(size, weight);
}

void NullSpaceWorkspace::reserve(int max_rows, int cols) {
  max_rows_ = max_rows;
  cols_ = cols;
  J_.resize(static_cast<Eigen::Index>(max_rows) * cols);
  B_.resize(static_cast<Eigen::Index>(max_rows) * cols);
  G_.resize(static_cast<Eigen::Index>(max_rows) * max_rows);
}

Eigen::Map<Eigen::MatrixXd, Eigen::Aligned16> NullSpaceWorkspace::J(int rows) {
  if (rows > max_rows_) reserve(rows, cols_);
  return Eigen::Map<Eigen::MatrixXd, Eigen::Aligned16>(J_.data(), rows, cols_);
}

void NullSpaceWorkspace::projector(int rows, double lambda, Eigen::MatrixXd& N) {
  // With L L' = J J' + lambda^2 I and B = L^-1 J, J^+ J = B'B: N = I - B'B,
  // built as a symmetric rank-m update (half the products of J' (LL')^-1 J).
  // Every matrix is packed as a MatrixXd of its size would be, in storage
  // sized once: the same arithmetic as on fresh matrices, no allocation.
  using Packed = Eigen::Map<Eigen::MatrixXd, Eigen::Aligned16>;
  const Eigen::Index m = rows, n = cols_;
  const Packed J(J_.data(), m, n);
  Packed G(G_.data(), m, m), B(B_.data(), m, n);
  G.setZero();
  G.selfadjointView<Eigen::Lower>().rankUpdate(J);
  G.diagonal().array() += lambda * lambda;
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(G);  // in place
  B = J;
  llt.matrixL().solveInPlace(B);
  N.setIdentity(n, n);
  N.selfadjointView<Eigen::Lower>().rankUpdate(B.transpose(), -1.0);
  for (Eigen::Index c = 1; c < n; ++c)
    for (Eigen::Index r = 0; r < c; ++r) N(r, c) = N(c, r);
}

}  // namespace hallux::controller
