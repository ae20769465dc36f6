#pragma once
// Sole contact points as the QP sees them: each point carries a linearised
// friction cone of four unit basis vectors (force = Q rho, rho >= 0), its
// world position and its linear Jacobian rows.  Heel-part and toe-link points
// stay separate (they sit on different links).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "hallux/controller/robot_dynamics.hpp"

namespace hallux::controller {

constexpr int kBasisPerContact = 4;

// Four unit vectors at the edges of the friction pyramid |f_t| <= mu f_n
// around `normal`, each n + mu t_k normalised (t_k = +-x, +-y of the plane).
Eigen::Matrix<double, 3, kBasisPerContact> friction_basis(double mu,
                                                          const Eigen::Vector3d& normal = Eigen::Vector3d::UnitZ());

// World position of a sole point at `local` on a link at pose X.
inline Eigen::Vector3d contact_point_position(const Eigen::Isometry3d& X, const Eigen::Vector3d& local) {
  const Eigen::Vector3d r = X.linear() * local;
  return X.translation() + r;
}

struct ContactPointState {
  int index = -1;  // in RobotModel::contacts
  int link = -1;
  int foot = 0;
  bool on_toe = false;
  bool active = true;                                  // may carry force this tick
  Eigen::Vector3d local = Eigen::Vector3d::Zero();     // sole point, link frame
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world
  Matrix3X J;                                          // 3 x nv, linear velocity of the point
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();      // Jdot v
  Eigen::Matrix<double, 3, kBasisPerContact> Q;        // friction basis, world
};

class ContactSet {
 public:
  ContactSet(const model::RobotModel& model, double mu);
  int size() const { return static_cast<int>(points_.size()); }
  int num_rho() const { return kBasisPerContact * size(); }
  double mu() const { return mu_; }
  // Positions, Jacobians and biases from the dynamics' current state.
  void update(const RobotDynamics& dyn);
  std::vector<ContactPointState>& points() { return points_; }
  const std::vector<ContactPointState>& points() const { return points_; }
  // J_c' Q: the generalised force of rho (nv x num_rho).
  void generalized_force_map(int nv, Eigen::MatrixXd& JtQ) const;
  // World force on each point from the multipliers.
  std::vector<Eigen::Vector3d> forces(const Eigen::VectorXd& rho) const;
  void forces(const Eigen::VectorXd& rho, std::vector<Eigen::Vector3d>& f) const;  // into f, its storage kept

 private:
  std::vector<ContactPointState> points_;
  double mu_;
  Eigen::Matrix<double, 3, kBasisPerContact> basis_;
};

}  // namespace hallux::controller
