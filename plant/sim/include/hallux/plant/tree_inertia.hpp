#pragma once
// The robot's mass matrix M, factorised, and its bodies' Jacobians, built
// from one state's body poses by the composite-rigid-body method.
//
// Why not Simbody: the plant's linearly implicit step needs M^-1 on some 26
// columns a tick and J^T on as many; Simbody offers them one column a call
// (multiplyByMInv 2.0 us, multiplyBySystemJacobianTranspose 1.0 us on the
// 36-mobility toe model) and calcM makes M from n multiplyByM calls (51 us).
// Here M costs a pass over the tree, its Cholesky factor and all columns'
// solves a few dense products, and a body's J^T only its ancestors' axes.
// The test TreeInertia checks M against Simbody's calcM and J^T against
// multiplyBySystemJacobianTranspose.

#include <Simbody.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <vector>

namespace hallux::plant {

class TreeInertia {
 public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;

  // The topology and mass properties of `matter` (free or pin mobilizers
  // only; throws std::invalid_argument naming any other).
  TreeInertia(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state);

  // M and the mobilities' axes at `state` (realised to Stage::Position),
  // and M's Cholesky factor.
  void update(const SimTK::State& state);

  const Eigen::MatrixXd& mass_matrix() const { return m_; }
  // Solves M X = B in place (B: n rows, any number of columns).
  void solve_in_place(Eigen::Ref<Eigen::MatrixXd> b) const { llt_.solveInPlace(b); }

  // out = J_b^T f for a spatial force f = (moment about the body's origin,
  // force), ground axes, on mobilized body `body`; out has n entries, zero
  // off the body's chain.
  void jacobian_transpose(SimTK::MobilizedBodyIndex body, const Vector6& f, Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  struct Body {
    int parent = -1;  // mobilized body index; -1 for those on ground
    int first_u = 0, nu = 0;
    double mass = 0.0;
    SimTK::Vec3 com_B;       // mass centre in the body frame
    SimTK::Mat33 inertia_c;  // about the mass centre, body axes
    SimTK::Vec3 axis_B;      // pin: the rotation axis in the body frame
    SimTK::Vec3 point_B;     // pin: a point on it, body frame
  };

  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<Body> bodies_;  // by mobilized body index; [0] is ground
  int n_ = 0;
  // Per mobility: its spatial axis (angular; velocity of the point at the
  // ground origin), ground axes.
  Eigen::Matrix<double, 6, Eigen::Dynamic> axes_;
  std::vector<Eigen::Matrix<double, 6, 6>> composite_;  // by body: subtree's spatial inertia about the ground origin
  std::vector<SimTK::Vec3> origin_;                     // by body: its origin in ground
  Eigen::MatrixXd m_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace hallux::plant
