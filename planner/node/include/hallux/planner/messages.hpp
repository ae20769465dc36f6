#pragma once
// Conversions between the planner's types and the LCM messages, and the
// checks that keep malformed input out of the plan.

#include <string>
#include <vector>

#include "hallux/footstep_plan_t.hpp"
#include "hallux/footstep_t.hpp"
#include "hallux/model/robot_model.hpp"
#include "hallux/model/robot_pose.hpp"
#include "hallux/planner/walking_plan.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/walking_plan_t.hpp"

namespace hallux::planner {

footstep_t to_message(const Footstep& step);
Footstep from_message(const footstep_t& msg);
footstep_plan_t to_message(const std::vector<Footstep>& steps, bool replace, int64_t utime);

// "" when the plan is usable, else what is wrong with it (names the step).
std::string check_footstep_plan(const footstep_plan_t& msg);
// How far a step may land from the foothold before it: horizontally the
// planner's largest step length (GaitParameters::validate), vertically half a
// leg.  A step beyond it is a typing error or garbage, and the QP would chase
// it until the robot falls.
constexpr double kStepReach = 1.5;  // m
constexpr double kStepRise = 0.5;   // m
// "" when every step of a checked plan lies within reach of the one before
// it, the first within reach of the nearest of `before` (the feet as they
// stand, or the last queued step); else which step and how far.
std::string check_reach(const footstep_plan_t& msg, const std::vector<Foothold>& before);
// "" when the state can be planned from, else what is wrong (sizes, NaN,
// joints the model does not have).
std::string check_state(const robot_state_t& msg, const model::RobotModel& model);
// The state's configuration in model joint order (joints it lacks stay 0).
model::RobotPose pose_from_state(const robot_state_t& msg, const model::RobotModel& model);

// The plan at `sample` for tick/utime, with up to `preview` upcoming
// footsteps (0 = all).
walking_plan_t to_message(const WalkingPlan& plan, const PlanSample& sample, int64_t tick, int64_t utime, int preview);

}  // namespace hallux::planner
