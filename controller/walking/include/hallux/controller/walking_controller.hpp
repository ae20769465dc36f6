#pragma once
// The controller of hallux-controller: the walking layer (walking_layer.hpp)
// over the whole-body core (whole_body_core.hpp).  Each tick:
//   ROBOT_STATE -> RobotStateInput -> RobotDynamics::set_state
//     -> WalkingLayer::update      (plan + state -> WholeBodyCommand)
//     -> WholeBodyCore::solve      (WholeBodyCommand -> QP -> torques)
//     -> ControllerOutput          (or the fallback hold if the QP failed)
// The nominal posture (privileged joints, pelvis and chest orientation, CoM
// height) is the standing IK's unless one is given.

#include <Eigen/Core>
#include <string>

#include "hallux/controller/controller_parameters.hpp"
#include "hallux/controller/fallback_hold.hpp"
#include "hallux/controller/robot_dynamics.hpp"
#include "hallux/controller/robot_state_input.hpp"
#include "hallux/controller/walking_layer.hpp"
#include "hallux/controller/whole_body_core.hpp"
#include "hallux/model/robot_pose.hpp"

namespace hallux::controller {

// The joint command of one tick, model joint order.  The plant applies
// tau + kp (q_des - q) - kd qd; kp = kd = 0 while the QP works.
struct ControllerOutput {
  bool qp_ok = false;
  std::string status = "none";  // "optimal" or why the fallback hold ran
  Eigen::VectorXd tau, q_des, kp, kd;
  double dynamics_us = 0.0, walking_us = 0.0, total_us = 0.0;  // wall time of the tick's parts
  double total_cpu_us = 0.0;  // the tick's thread CPU time (without time the core ran other work)
};

class WalkingController {
 public:
  WalkingController(const model::RobotModel& model, const ControllerParameters& parameters,
                    const model::RobotPose* nominal = nullptr);
  WalkingController(const WalkingController&) = delete;
  WalkingController& operator=(const WalkingController&) = delete;

  const ControllerOutput& update(const RobotStateInput& state);

  // The planner's newest command; without one (or after clear) the robot
  // balances over the middle of its feet.
  void set_walking_command(const WalkingCommand& cmd) { walking_.set_walking_command(cmd); }
  void clear_walking_command() { walking_.clear_walking_command(); }
  // Re-latch the feet's hold poses next tick.
  void reset_standing_reference() { walking_.reset_standing_reference(); }

  const model::RobotModel& model() const { return model_; }
  const ControllerParameters& parameters() const { return parameters_; }
  const model::RobotPose& nominal() const { return nominal_; }
  double nominal_com_height() const { return walking_.nominal_com_height(); }
  const RobotDynamics& dynamics() const { return dyn_; }
  const WholeBodyCore& core() const { return core_; }
  const ControllerOutput& output() const { return out_; }
  const WalkingStatus& walking() const { return walking_.status(); }
  const WalkingCommand* walking_command() const { return walking_.walking_command(); }
  const WholeBodyCommand& command() const { return command_; }
  const WholeBodyOutput& whole_body() const { return whole_body_; }
  const WholeBodyDiagnostics& diagnostics() const { return diagnostics_; }

 private:
  bool within_effort(const Eigen::VectorXd& tau) const;

  model::RobotModel model_;
  ControllerParameters parameters_;
  model::RobotPose nominal_;
  RobotDynamics dyn_;
  WholeBodyCore core_;
  WalkingLayer walking_;
  FallbackHold fallback_;
  WholeBodyCommand command_;
  WholeBodyOutput whole_body_;
  WholeBodyDiagnostics diagnostics_;
  ControllerOutput out_;
};

}  // namespace hallux::controller
