#pragma once
// Momentum-based whole-body QP controller (Koolen et al. 2016, as used in
// Agarwal & Popovic): decision variables x = [vdot; rho].
//   objectives   momentum rate (from ICP feedback), pelvis and chest
//                orientation, feet in contact held still, privileged posture
//                in the null space of those motion tasks, vdot and rho
//                regularisation
//   constraints  floating-base rows of M vdot + h = J' Q rho; the toe rows
//                with the toe spring torque tau = -k theta - b theta_dot
//                (the toe is passive, so its acceleration is the dynamics');
//                rho >= rho_min
// Joint torques come from inverse dynamics with the solved vdot and contact
// forces.  If the QP fails the command falls back to a joint PD hold of the
// nominal posture plus static standing torques.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hallux/controller/contacts.hpp"
#include "hallux/controller/foot_modes.hpp"
#include "hallux/controller/formulation.hpp"
#include "hallux/controller/icp_feedback.hpp"
#include "hallux/controller/knee_state_machine.hpp"
#include "hallux/controller/robot_dynamics.hpp"
#include "hallux/controller/robot_state_input.hpp"
#include "hallux/controller/walking_command.hpp"
#include "hallux/model/robot_pose.hpp"
#include "hallux/qp/qp_solver.hpp"

namespace hallux::controller {

// Weights and gains.  Unless a comment says otherwise they are guesses tuned
// by hand on standing and pushes in this simulator (the paper's code base
// figures are in NOTES-reference-parameters.md; its units differ).
struct ControllerOptions {
  double gravity = 9.81;
  double mu = 0.7;                 // QP friction (plant 0.9: a margin; 0.5 made the toe-off slide more)
  double toe_stiffness = 300.0;    // N m/rad, must match the plant's spring
  double toe_damping = 0.5;        // N m s/rad, must match the plant's damper
  bool compensate_joint_damping = true;  // add the URDF viscous damping back
  IcpGains icp;

  // Momentum rate, in (N)^2 and (N m)^2: 0.1 N^-2 makes 1 m/s^2 of CoM error
  // on 150 kg cost ~2e3, below a foot slipping by 1 m/s^2.
  double w_linear_momentum = 0.1;
  double w_angular_momentum = 0.01;
  double w_rho = 1e-5;             // paper's code base
  double w_vdot = 0.005;           // paper's code base (joint acceleration)
  double w_vdot_toe = 1e-8;        // passive toe: its acceleration is the dynamics', not to be regularised
  double w_foot = 1e4;             // feet in contact: zero spatial acceleration
  double kp_foot = 100.0;          // 1/s^2, pulls a creeping foot back (guess)
  // The toe link on the ground is held by the ground and its passive joint:
  // pulling it to its touchdown pose fought the foot's hold when the toe had
  // landed bent (after the walk the CoP stayed 3.4 cm behind the desired CMP
  // and the toe model fell forwards), so it is only kept from accelerating.
  double kp_toe_link = 0.0;
  // 1/s.  Damps a foot in contact rocking on its toe link: with the stiction
  // contact and kd = 0 the toe model rocked heel-up at ~14 Hz under the
  // controller and fell within 3 s of standing (the Stribeck friction's creep
  // had damped it); the toe walk completed in 2/5 and 1/5 perturbed runs at
  // kd = 0 and 3, 4/5 at 8
  // and 9/9 at 15 and 25 (hallux-walk-trace).  Under Stribeck friction a
  // kd > 0 fed the feet's contact chatter back (29 rad/s^2 ankle-roll demands).
  double kd_foot = 20.0;
  double w_pelvis = 50.0, kp_pelvis = 150.0, kd_pelvis = 25.0;
  double w_chest = 20.0, kp_chest = 150.0, kd_chest = 25.0;
  // privileged posture; w = 5 made the flat feet creep 6.6 mm in 10 s, 1-2 keeps both models < 3.5 mm
  double w_posture = 2.0, kp_posture = 60.0, kd_posture = 15.0;
  bool latch_standing_centre = false;  // see update(): standing ICP reference
  // --- walking (all guesses unless marked) ---
  double w_swing = 50.0, kp_swing = 400.0, kd_swing = 40.0;  // swing foot pose
  // The swing starts where the foot really is (rolled onto its toes, not
  // flat as planned) and blends onto the plan over this fraction of the swing.
  double swing_blend_phase = 0.3;
  // Paper: the vertical momentum is left free and the knees set the height.
  // Entirely free, toe-offs asked for 4 kN (2.7 m g) and runs diverged; a
  // light damping of the vertical CoM velocity (no height target) stays.
  double w_linear_momentum_z_walking = 0.01;
  double kd_height_walking = 10.0;  // 1/s (a guess)
  KneeStateParameters knee;                  // paper's states, fractions and angles
  double knee_limit_margin = 0.05;           // rad above the knee's lower limit (0): the stop is not in the QP's model
  double kp_knee_straight = 150.0, kd_knee_straight = 20.0;
  double kp_knee_bent = 100.0, kd_knee_bent = 15.0;
  // The knee's privileged target moves towards its state's angle at most this
  // fast (the paper's code base ramps its straightening at 1 rad/s); a step
  // to Bent's 1.5 rad on a foot pivoting on its toes flung the heel up to a
  // -1 rad toe angle in 30 ms and the walk diverged (a guess).
  double knee_target_rate = 4.0;  // rad/s
  double w_knee = 2.0;                       // privileged row weight of the knees while walking (20 fought the momentum task)
  double knee_coupling = -0.5;               // hip and ankle pitch follow -0.5 x the knee's acceleration (paper's code base)
  FootModeParameters feet;
  bool toe_off = true;                       // terminal-stance toe-off / front-edge pivot when the plan hints it
  // ... and the desired CMP has come within this of the pivot line (toe axis,
  // or the flat sole's front edge), in the foot's x (a guess; the paper's code
  // base used 0.05 m for the CoP).
  double toe_off_cmp_distance = 0.03;
  // ... and the other foot carries at least this share of the weight: rolling
  // onto one toe link while the leading foot had not taken load put 3 kN on
  // that toe and the run diverged (a guess).
  double toe_off_min_other_load = 0.3;
  // Toe-off angle beyond which the knee stops bending further (the paper's
  // code base caps toe-off at 45 deg); the toe angle is negative, heel up.
  // Also capped where the spring's torque k |theta| equals the whole weight
  // pressing at the middle of the toe link's sole: past that only ground
  // forces above m g can hold the toe link flat (seen with k = 1000: 8 kN
  // asked at a 0.13 rad toe-off and the run diverged).
  double max_toe_off_angle = 0.6;  // rad
  double toe_off_load_fraction = 1.0;
  // The same bound, live: the toe link stays flat only while the toe-off
  // foot's measured ground force N holds the spring, N * lever >= k |theta|.
  // Past toe_off_load_share of that the toe angle is pulled back (a joint
  // task on the toe, which the QP can only meet by pitching the foot): without
  // it the QP kept the bending toe link down by pushing harder (4 kN, 2.7 m g,
  // with the other foot unloaded) and threw the robot up at lift-off.  It is a
  // feasibility bound, not a toe trajectory: below it the toe angle is free.
  double toe_off_load_share = 0.7;              // a guess
  double w_toe_limit = 100.0, kp_toe_limit = 400.0, kd_toe_limit = 40.0;  // guesses
  double rho_min = 0.0;            // N per basis vector
  double null_space_damping = 1e-3;
  int qp_max_iterations = 300;
  std::string chest_link = "utorso";

  // Fallback joint PD (the gains that hold Atlas in plant tests).
  double fallback_kp_leg = 3000.0, fallback_kd_leg = 5.0;
  double fallback_kp_arm = 300.0, fallback_kd_arm = 0.5;
};

struct ControllerOutput {
  bool qp_ok = false;
  std::string status = "none";      // "optimal" or why the fallback ran
  Eigen::VectorXd tau;              // model joint order; toe entries: spring torque (not commanded)
  // Fallback PD setpoints (kp = 0 when the QP worked).
  Eigen::VectorXd q_des, kp, kd;
  Eigen::VectorXd vdot;             // nv (RobotDynamics order)
  Eigen::VectorXd rho;
  std::vector<Eigen::Vector3d> contact_forces;  // per ContactSet point, world
  IcpFeedbackResult icp;
  Eigen::Vector2d icp_reference = Eigen::Vector2d::Zero();  // the ICP being tracked (planner's or standing)
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d foot_force[2];    // sum over each foot (heel part + toe link)
  FootMode foot_mode[2] = {FootMode::Support, FootMode::Support};
  KneeState knee_state[2] = {KneeState::Straight, KneeState::Straight};
  bool walking = false;             // a walking command is being followed
  double knee_desired[2] = {0.0, 0.0};
  bool have_measured_cmp = false;   // the heel parts carry weight
  Eigen::Vector2d measured_cmp = Eigen::Vector2d::Zero();  // from the heel-part wrenches (toe links excluded)
  double equality_residual = 0.0;   // max |A_eq x - b_eq|
  double id_base_residual = 0.0;    // max |tau_base| of inverse dynamics (should be ~0)
  int qp_iterations = 0;
  int active_set_size = 0;
  double qp_objective = 0.0;
  std::vector<std::pair<std::string, double>> task_costs;
  double dynamics_us = 0.0, qp_build_us = 0.0, qp_us = 0.0, id_us = 0.0, total_us = 0.0;
};

class WholeBodyController {
 public:
  // The nominal posture (privileged joints, pelvis/chest orientation, CoM
  // height) is the standing IK's when `nominal` is null.
  WholeBodyController(const model::RobotModel& model, const ControllerOptions& options,
                      const model::RobotPose* nominal = nullptr);

  const model::RobotModel& model() const { return model_; }
  const ControllerOptions& options() const { return options_; }
  ControllerOptions& options() { return options_; }
  const RobotDynamics& dynamics() const { return dyn_; }
  const ContactSet& contacts() const { return contacts_; }
  const Formulation& formulation() const { return formulation_; }
  const qp::QpProblem& problem() const { return problem_; }
  const model::RobotPose& nominal() const { return nominal_; }
  double nominal_com_height() const { return nominal_com_height_; }

  // The planner's newest command (ICP reference, supports, swing target);
  // without one (or after clear) the ICP is held over the centre of the
  // support polygon (as on the first tick; see reset_standing_reference) at
  // the nominal CoM height.
  void set_walking_command(const WalkingCommand& cmd) {
    command_ = cmd;
    have_command_ = true;
  }
  void clear_walking_command() { have_command_ = false; }
  // Re-latch the standing ICP reference and the feet's hold poses next tick.
  void reset_standing_reference() { have_standing_centre_ = have_holds_ = false; }

  const ControllerOutput& update(const RobotStateInput& state);
  const ControllerOutput& output() const { return out_; }

 private:
  void fallback(const RobotStateInput& state, const std::string& why);
  void update_walking_state(const RobotStateInput& state);
  void set_active_contacts();
  void add_foot_tasks(std::vector<TaskRows>& motion, double t);
  void add_toe_limit_tasks(std::vector<TaskRows>& motion, const RobotStateInput& state);
  double toe_angle_bound(int side, double load) const;
  PrivilegedPosture privileged_targets(const RobotStateInput& state);

  model::RobotModel model_;
  ControllerOptions options_;
  RobotDynamics dyn_;
  ContactSet contacts_;
  Formulation formulation_;
  qp::QpProblem problem_;
  qp::QpSolver solver_;
  qp::QpResult result_;
  model::RobotPose nominal_;
  Eigen::Matrix3d pelvis_des_, chest_des_;
  int chest_link_ = -1;
  double nominal_com_height_ = 0.0;
  Eigen::VectorXd static_torques_;
  WalkingCommand command_;
  bool have_command_ = false;
  FootModeTracker feet_[2];
  KneeStateMachine knees_[2];
  int knee_joint_[2] = {-1, -1}, hip_pitch_joint_[2] = {-1, -1}, ankle_pitch_joint_[2] = {-1, -1};
  Eigen::Vector3d front_edge_[2];  // centre of the sole's front edge, foot link frame
  double pivot_x_[2] = {0.0, 0.0};   // foot frame x of the toe-off pivot line
  Eigen::Vector3d liftoff_dp_[2], liftoff_drot_[2];
  double knee_target_[2] = {0.0, 0.0};  // rate-limited privileged knee angle
  double toe_off_angle_limit_[2] = {0.0, 0.0};
  double toe_lever_[2] = {0.0, 0.0};  // mean distance of the toe link's sole points ahead of its joint
  long long last_tick_ = -1;  // actual minus planned foot pose at lift-off
  Eigen::Vector2d standing_centre_ = Eigen::Vector2d::Zero();
  bool have_standing_centre_ = false;
  Eigen::Isometry3d foot_hold_[2], toe_hold_[2];
  bool have_holds_ = false;
  ControllerOutput out_;
  std::vector<int> eq_rows_;  // base rows + toe rows of v
};

}  // namespace hallux::controller
