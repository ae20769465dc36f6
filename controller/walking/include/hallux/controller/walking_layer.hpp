#pragma once
// The walking layer: what a gait asks of the whole body each tick.  From the
// measured state and the planner's newest command it keeps each foot's mode
// (foot_modes.hpp) and each knee's state (knee_state_machine.hpp), holds the
// feet where they landed, decides toe-off, and turns the ICP reference into a
// desired momentum rate; then it writes all of it as plain data for the
// whole-body core (WholeBodyCommand): motion tasks, contacts, the privileged
// posture, the passive toes.  Without a walking command it balances over the
// middle of the feet.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "hallux/controller/controller_parameters.hpp"
#include "hallux/controller/icp_feedback.hpp"
#include "hallux/controller/robot_state_input.hpp"
#include "hallux/controller/walking_command.hpp"
#include "hallux/controller/whole_body_command.hpp"
#include "hallux/model/robot_pose.hpp"

namespace hallux::controller {

// What the walking layer decided this tick, for logs, plots and tests.
struct WalkingStatus {
  bool walking = false;  // a walking command is being followed
  FootMode foot_mode[2] = {FootMode::Support, FootMode::Support};
  KneeState knee_state[2] = {KneeState::Straight, KneeState::Straight};
  double knee_desired[2] = {0.0, 0.0};  // rad, the knees' privileged targets
  IcpFeedbackResult icp;
  Eigen::Vector2d icp_reference = Eigen::Vector2d::Zero();  // the ICP being tracked (planner's or standing)
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_velocity = Eigen::Vector3d::Zero();
  bool have_measured_cmp = false;                          // the heel parts carry weight
  Eigen::Vector2d measured_cmp = Eigen::Vector2d::Zero();  // from the heel-part wrenches (toe links excluded)
  double load_share[2] = {0.0, 0.0};                       // each foot's wanted share of the net contact force
};

class WalkingLayer {
 public:
  // `nominal`: the standing posture (privileged joints, pelvis and chest
  // orientation, CoM height).
  WalkingLayer(const model::RobotModel& model, const ControllerParameters& parameters, const model::RobotPose& nominal,
               double mass);

  void set_walking_command(const WalkingCommand& cmd) {
    command_ = cmd;
    have_command_ = true;
  }
  void clear_walking_command() { have_command_ = false; }
  // Re-latch the feet's hold poses next tick.
  void reset_standing_reference() { have_holds_ = false; }
  double nominal_com_height() const { return nominal_com_height_; }
  // The planner's command in use, or null without one.
  const WalkingCommand* walking_command() const { return have_command_ ? &command_ : nullptr; }

  // `dyn` holds `state`.  Fills `out` (contacts in the model's contact order).
  void update(const RobotStateInput& state, const RobotDynamics& dyn, WholeBodyCommand& out);
  const WalkingStatus& status() const { return status_; }

 private:
  void latch_holds(const RobotStateInput& state, const RobotDynamics& dyn);
  void update_modes(const RobotStateInput& state, const RobotDynamics& dyn);
  void set_contacts(WholeBodyCommand& out) const;
  void balance(const RobotStateInput& state, const RobotDynamics& dyn, WholeBodyCommand& out);
  void add_foot_tasks(double t, WholeBodyCommand& out) const;
  void add_toe_limit_tasks(const RobotStateInput& state, WholeBodyCommand& out) const;
  void set_posture(const RobotStateInput& state, const RobotDynamics& dyn, WholeBodyCommand& out);
  void set_passive_toes(const RobotStateInput& state, WholeBodyCommand& out) const;
  void set_regularisation(int nv, const RobotDynamics& dyn, WholeBodyCommand& out) const;
  double toe_angle_bound(int side, double load, double stiffness) const;
  double toe_tip_threshold(int side) const;
  double toe_limit_fade(int side, const RobotStateInput& state) const;
  double toe_limit_onset(double gap) const;
  double toe_limit_stiffness_scale(double stiffness) const;
  bool transfer_unloads(int side) const;
  bool behind_pivot(size_t contact) const;
  void keep_heels_loaded(double per_basis, WholeBodyCommand& out) const;
  double unload_fraction(int side) const;
  double ramp_in_fraction(int side, double t) const;
  void bound_foot_forces(const RobotStateInput& state, WholeBodyCommand& out) const;
  bool on_front_edge(size_t contact) const;
  bool in_front_row(size_t contact) const;
  void bound_front_rows(const RobotStateInput& state, double per_basis, WholeBodyCommand& out) const;
  void update_front_rows(const RobotStateInput& state);
  int trailing_foot() const;
  Eigen::Vector3d cop_reference(int side, bool exit, const RobotDynamics& dyn) const;
  void distribute_load(double t, const RobotDynamics& dyn, WholeBodyCommand& out);
  ContactWrenchGoal& next_goal(WholeBodyCommand& out, size_t index);
  void keep_goals(WholeBodyCommand& out, size_t count);
  void update_toe_tips(const RobotStateInput& state, const RobotDynamics& dyn);
  void update_unload_limits(const RobotDynamics& dyn);
  double foot_force_bound(int side) const;

  const model::RobotModel& model_;
  ControllerParameters p_;
  double mass_;
  model::RobotPose nominal_;
  Eigen::Matrix3d pelvis_des_, chest_des_;
  int chest_link_ = -1;
  double nominal_com_height_ = 0.0;
  int knee_joint_[2] = {-1, -1}, hip_pitch_joint_[2] = {-1, -1}, ankle_pitch_joint_[2] = {-1, -1};
  Eigen::Vector3d front_edge_[2];     // centre of the sole's front edge, foot link frame
  double pivot_x_[2] = {0.0, 0.0};    // foot frame x of the toe-off pivot line
  double toe_lever_[2] = {0.0, 0.0};  // mean distance of the toe link's sole points ahead of its joint
  Eigen::Vector3d heel_centre_[2];    // centre of the heel part's sole points, foot link frame
  Eigen::Vector3d toe_centre_[2];     // centre of the toe link's sole points, toe link frame
  Eigen::Vector3d toe_tip_[2];        // centre of the toe link's front sole edge, toe link frame

  WalkingCommand command_;
  bool have_command_ = false;
  FootModeTracker feet_[2];
  KneeStateMachine knees_[2];
  Eigen::Isometry3d foot_hold_[2], toe_hold_[2];  // where the feet landed
  // An unloading toe link too lightly pressed to hold its spring flat pivots
  // on its tip (latched until lift-off), held where the pivot started.
  bool on_toe_tip_[2] = {false, false};
  Eigen::Isometry3d toe_tip_hold_[2];
  // What is left of a toe-off foot's front row (toe_off.front_row_release), 0 to 1.
  double front_row_keep_[2] = {0.0, 0.0};
  // The most a transfer may have unloaded each foot, from last tick's ICP
  // lag and desired CMP (1: no limit).
  double unload_limit_[2] = {1.0, 1.0};
  bool have_holds_ = false;
  Eigen::Vector3d liftoff_dp_[2], liftoff_drot_[2];  // actual minus planned foot pose at lift-off
  double knee_target_[2] = {0.0, 0.0};               // rate-limited privileged knee angle
  long long last_tick_ = -1;
  double touchdown_time_[2] = {-1e9, -1e9};             // s, when each foot last landed
  Eigen::Vector2d last_cmp_ = Eigen::Vector2d::Zero();  // last tick's desired CMP (toe-off readiness)
  double ground_height_ = 0.0;                          // m, mean world z of the sole points on the ground
  WalkingStatus status_;
  // per-tick scratch, kept so that a tick allocates nothing
  std::vector<Eigen::Vector2d> support_points_;
  SupportPolygon support_;
  Eigen::VectorXd extra_store_;
  std::vector<ContactWrenchGoal> spare_goals_;
};

}  // namespace hallux::controller
