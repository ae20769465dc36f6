#pragma once
// The whole-body core of the momentum-based controller (Koolen et al. 2016,
// as used by Agarwal & Popovic): from a WholeBodyCommand and the dynamics of
// the current state to joint torques, through one QP over x = [vdot; rho]:
//   objectives   momentum rate, the motion tasks, the privileged posture in
//                their null space (paper eq. 5-6), vdot and rho regularisation
//   constraints  floating-base rows of M vdot + h = J' Q rho, the passive
//                joints' rows with their known torque; rho within its bounds
// then inverse dynamics with the solved vdot and contact forces.  It knows
// nothing of walking; the caller decides every task, contact and weight.

#include <Eigen/Core>
#include <vector>

#include "hallux/controller/contacts.hpp"
#include "hallux/controller/formulation.hpp"
#include "hallux/controller/robot_dynamics.hpp"
#include "hallux/controller/whole_body_command.hpp"
#include "hallux/controller/whole_body_output.hpp"
#include "hallux/qp/qp_solver.hpp"

namespace hallux::controller {

struct CoreParameters {
  double mu = 0.7;                       // friction coefficient of the QP's cones (below the plant's 0.9: a margin)
  bool compensate_joint_damping = true;  // add the URDF's viscous joint damping back onto the torques
  double null_space_damping = 1e-3;      // damping of the motion tasks' pseudo-inverse in the posture's projector
  int qp_max_iterations = 300;           // active-set iterations before the QP counts as failed
};

class WholeBodyCore {
 public:
  WholeBodyCore(const model::RobotModel& model, const CoreParameters& parameters);

  const ContactSet& contacts() const { return contacts_; }
  const Formulation& formulation() const { return formulation_; }
  const qp::QpProblem& problem() const { return problem_; }
  const CoreParameters& parameters() const { return parameters_; }
  // Passive joints in the order of the equality rows after the six base rows.
  const std::vector<int>& passive_joints() const { return passive_joints_; }

  // `dyn` holds this tick's state.  Returns out.ok; on a failed QP the warm
  // start is dropped and `out` says why in `status`.
  bool solve(const RobotDynamics& dyn, const WholeBodyCommand& command, WholeBodyOutput& out,
             WholeBodyDiagnostics& diagnostics);

 private:
  void add_tasks(const RobotDynamics& dyn, const WholeBodyCommand& command);
  void add_dynamics_rows(const RobotDynamics& dyn, const WholeBodyCommand& command);
  void set_bounds(const WholeBodyCommand& command);
  void inverse_dynamics(const RobotDynamics& dyn, const WholeBodyCommand& command, WholeBodyOutput& out,
                        WholeBodyDiagnostics& diagnostics);

  const model::RobotModel& model_;
  CoreParameters parameters_;
  ContactSet contacts_;
  Formulation formulation_;
  qp::QpProblem problem_;
  qp::QpSolver solver_;
  qp::QpResult result_;
  std::vector<int> passive_joints_;
  std::vector<int> eq_rows_;  // rows of v in the dynamics equality: the base's six, then the passive joints'
  // per-tick scratch, sized once
  Eigen::MatrixXd M_rows_, JtQ_, N_;
  Eigen::VectorXd h_, lower_, upper_, tau_v_;
  TaskScratch scratch_;
  NullSpaceWorkspace null_space_;
  std::vector<PointForce> point_forces_;
};

}  // namespace hallux::controller
