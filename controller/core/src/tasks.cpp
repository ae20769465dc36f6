#include "hallux/controller/tasks.hpp"

#include <Eigen/Cholesky>

namespace hallux::controller {

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

TaskRows orientation_task(const std::string& name, const RobotDynamics& dyn, int link,
                          const Eigen::Matrix3d& R_des, double kp, double kd, double weight) {
  TaskRows t;
  t.name = name;
  Matrix6X J;
  dyn.frame_jacobian(link, Eigen::Vector3d::Zero(), J);
  const Eigen::Matrix3d R = dyn.link_pose(link).linear();
  const Eigen::Vector3d w = dyn.link_twist(link).head<3>();
  const Eigen::Vector3d alpha = kp * rotation_log(R_des * R.transpose()) - kd * w;
  t.J = J.topRows<3>();
  t.b = alpha - dyn.frame_bias(link, Eigen::Vector3d::Zero()).head<3>();
  t.w = Eigen::VectorXd::Constant(3, weight);
  return t;
}

TaskRows still_link_task(const std::string& name, const RobotDynamics& dyn, int link,
                         const Eigen::Isometry3d& hold, double kp, double kd, double weight) {
  TaskRows t;
  t.name = name;
  Matrix6X J;
  dyn.frame_jacobian(link, Eigen::Vector3d::Zero(), J);
  t.J = J;
  const Eigen::Isometry3d X = dyn.link_pose(link);
  Vector6 error;
  error << rotation_log(hold.linear() * X.linear().transpose()), hold.translation() - X.translation();
  t.b = kp * error - kd * dyn.link_twist(link) - dyn.frame_bias(link, Eigen::Vector3d::Zero());
  t.w = Eigen::VectorXd::Constant(6, weight);
  return t;
}

TaskRows momentum_rate_task(const Matrix6X& A, const Vector6& Adot_v, const Vector6& hdot_des,
                            const Vector6& weights) {
  TaskRows t;
  t.name = "momentum";
  t.J = A;
  t.b = hdot_des - Adot_v;
  t.w = weights;
  return t;
}

TaskRows privileged_posture_task(const RobotDynamics& dyn, const Eigen::VectorXd& q_nom, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, double kp, double kd, double weight,
                                 const Eigen::MatrixXd& N) {
  TaskRows t;
  t.name = "posture";
  Eigen::VectorXd a = Eigen::VectorXd::Zero(dyn.nv());
  const model::RobotModel& m = dyn.model();
  for (int j = 0; j < m.num_joints(); ++j) {
    if (m.joints[j].is_toe) continue;  // the toe is passive: its motion is the dynamics'
    const int k = dyn.joint_v(j);
    a[k] = kp * (q_nom[j] - q[j]) - kd * qd[j];
  }
  // Eq. 6 as rows N vdot = N vdot_p over the whole of v: the base part of
  // vdot_p is zero, and only its component in the motion tasks' null space
  // is asked for.
  t.J = N;
  t.b = N * a;
  t.w = Eigen::VectorXd::Constant(dyn.nv(), weight);
  return t;
}

TaskRows regularisation_task(const std::string& name, int col, int size, double weight) {
  TaskRows t;
  t.name = name;
  t.col = col;
  t.identity = true;
  t.b = Eigen::VectorXd::Zero(size);
  t.w = Eigen::VectorXd::Constant(size, weight);
  return t;
}

void null_space_projector(const Eigen::MatrixXd& J, double lambda, Eigen::MatrixXd& N) {
  const int n = static_cast<int>(J.cols());
  Eigen::MatrixXd JJt = J * J.transpose();
  JJt.diagonal().array() += lambda * lambda;
  const Eigen::LLT<Eigen::MatrixXd> llt(JJt);
  N = Eigen::MatrixXd::Identity(n, n) - J.transpose() * llt.solve(J);
}

}  // namespace hallux::controller
