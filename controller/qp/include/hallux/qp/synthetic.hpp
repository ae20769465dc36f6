// Synthetic QPs for the solver's tests and benchmark: random feasible
// problems, and a smoothly varying sequence shaped like the whole-body
// controller's problem (no robot model needed).
#pragma once

#include "hallux/qp/qp_solver.hpp"

#include <Eigen/Core>

namespace hallux::qp::synthetic {

// Random strictly convex QP built around a known feasible point: the last
// n_lower variables have lower bound 0 (about half of them at 0 in the
// feasible point), the first n_upper an upper bound, mi general rows C x >= d
// (about a third tight at the feasible point), me equality rows.
struct RandomSpec {
  int n = 70;
  int me = 6;
  int mi = 4;
  int n_lower = 48;
  int n_upper = 0;
  unsigned seed = 1;
};
QpProblem random_feasible_problem(const RandomSpec& spec, Eigen::VectorXd* feasible_point = nullptr);

// x = [generalized accelerations (6 + n_joints); contact basis multipliers
// (n_contacts * basis_per_contact)].  Equalities: floating-base rows of
// M qdd + h = Jc' Q rho.  Cost: centroidal wrench, feet accelerations,
// posture, base orientation tasks plus 5e-3 / 1e-5 regularisation.
// Bounds: rho >= rho_min.  Inequalities: |tau_j| <= torque_limit for
// n_torque_limits joints (two rows each).
struct ControllerSpec {
  int n_joints = 30;
  int n_contacts = 8;
  int basis_per_contact = 4;
  int n_torque_limits = 2;
  double torque_limit = 60.0;
  double mu = 0.7;
  double rho_min = 0.0;
  unsigned seed = 1;
};

class ControllerProblems {
 public:
  explicit ControllerProblems(const ControllerSpec& spec);

  int num_variables() const { return nv_ + nrho_; }
  // The problem at time t [s]; consecutive controller ticks are 1e-3 apart.
  // `out` keeps its storage between calls.
  void problem_at(double t, QpProblem& out) const;

 private:
  ControllerSpec spec_;
  int nv_ = 0, nrho_ = 0;
  Eigen::VectorXd mass_sqrt_;
  Eigen::MatrixXd mass_noise_, mass_wobble_;
  Eigen::VectorXd h0_, h_wobble_;
  Eigen::MatrixXd leg_jac_, leg_wobble_;  // joint part of the contact Jacobians
  Eigen::MatrixXd feet_jac_;              // 12 x nv
  Eigen::VectorXd posture_phase_, posture_amp_;
  Eigen::MatrixXd basis_;            // 3 x basis_per_contact
  Eigen::MatrixXd contact_offsets_;  // 3 x n_contacts, from the base
};

}  // namespace hallux::qp::synthetic
