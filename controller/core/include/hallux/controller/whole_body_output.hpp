#pragma once
// What the whole-body core answers (torques, accelerations, contact forces)
// and how it got there (timings, QP figures, cost of each task).

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace hallux::controller {

struct WholeBodyOutput {
  bool ok = false;                              // the QP was solved; else the rest is stale
  std::string status = "none";                  // "optimal", or why not
  Eigen::VectorXd tau;                          // model joint order; passive joints: their given torque
  Eigen::VectorXd vdot;                         // nv (RobotDynamics order)
  Eigen::VectorXd rho;                          // friction-cone multipliers, kBasisPerContact per contact point
  std::vector<Eigen::Vector3d> contact_forces;  // per contact point, world
  Eigen::Vector3d foot_force[2] = {Eigen::Vector3d::Zero(),
                                   Eigen::Vector3d::Zero()};  // per foot (heel part + toe link)
};

struct WholeBodyDiagnostics {
  double kinematics_us = 0.0;  // contact Jacobians, mass-matrix rows, bias, momentum matrix
  double qp_build_us = 0.0;    // tasks, null space, formulation
  double qp_us = 0.0;          // the solve
  double id_us = 0.0;          // inverse dynamics
  int qp_iterations = 0;
  int active_set_size = 0;
  double qp_objective = 0.0;
  double equality_residual = 0.0;                          // max |A_eq x - b_eq|
  double id_base_residual = 0.0;                           // max |tau_base| of inverse dynamics (should be ~0)
  std::vector<std::pair<std::string, double>> task_costs;  // per task, at the solution
};

}  // namespace hallux::controller
