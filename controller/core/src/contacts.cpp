#include "hallux/controller/contacts.hpp"

namespace hallux::controller {
namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}
}  // namespace

Eigen::Matrix<double, 3, kBasisPerContact> friction_basis(double mu, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d n = normal.normalized();
  // Any two tangents; for a z normal they are x and y.
  Eigen::Vector3d t1 = (std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  t1 = (t1 - t1.dot(n) * n).normalized();
  const Eigen::Vector3d t2 = n.cross(t1);
  Eigen::Matrix<double, 3, kBasisPerContact> Q;
  Q.col(0) = (n + mu * t1).normalized();
  Q.col(1) = (n - mu * t1).normalized();
  Q.col(2) = (n + mu * t2).normalized();
  Q.col(3) = (n - mu * t2).normalized();
  return Q;
}

ContactSet::ContactSet(const model::RobotModel& model, double mu) : mu_(mu), basis_(friction_basis(mu)) {
  for (size_t i = 0; i < model.contacts.size(); ++i) {
    const model::ContactPoint& c = model.contacts[i];
    ContactPointState p;
    p.index = static_cast<int>(i);
    p.link = c.link;
    p.foot = c.foot;
    p.on_toe = c.on_toe;
    p.local = c.sole_point();
    p.Q = basis_;
    points_.push_back(p);
  }
}

void ContactSet::update(const RobotDynamics& dyn) {
  // One frame Jacobian per contact link (the dynamics keeps it), shifted to
  // each point: v_p = v_o + w x r, a_p bias = a_o + alpha x r + w x (w x r).
  for (ContactPointState& p : points_) {
    const Matrix6X& J = dyn.origin_jacobian(p.link);
    const Vector6 b = dyn.frame_bias(p.link, Eigen::Vector3d::Zero());
    const Eigen::Isometry3d X = dyn.link_pose(p.link);
    const Eigen::Vector3d r = X.linear() * p.local;
    p.position = contact_point_position(X, p.local);
    p.J.noalias() = J.bottomRows<3>() - skew(r) * J.topRows<3>();
    const Eigen::Vector3d w = dyn.link_twist(p.link).head<3>();
    p.bias = b.tail<3>() + b.head<3>().cross(r) + w.cross(w.cross(r));
  }
}

void ContactSet::generalized_force_map(int nv, Eigen::MatrixXd& JtQ) const {
  JtQ.resize(nv, num_rho());
  for (int i = 0; i < size(); ++i)
    JtQ.middleCols<kBasisPerContact>(kBasisPerContact * i).noalias() = points_[i].J.transpose() * points_[i].Q;
}

std::vector<Eigen::Vector3d> ContactSet::forces(const Eigen::VectorXd& rho) const {
  std::vector<Eigen::Vector3d> f;
  forces(rho, f);
  return f;
}

void ContactSet::forces(const Eigen::VectorXd& rho, std::vector<Eigen::Vector3d>& f) const {
  f.resize(points_.size());
  for (int i = 0; i < size(); ++i) f[i] = points_[i].Q * rho.segment<kBasisPerContact>(kBasisPerContact * i);
}

}  // namespace hallux::controller
