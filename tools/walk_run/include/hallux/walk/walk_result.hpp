#pragma once
// How an in-process walk ended, where the robot ended up, and what happened
// on the way (per tick), with where the wall time went.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "hallux/planner/footsteps.hpp"
#include "hallux/planner/walking_plan.hpp"
#include "hallux/plant/plant.hpp"
#include "hallux/plant/plant_node.hpp"

namespace hallux::walk {

enum class WalkEnd { Completed, Fell, Error };
const char* to_string(WalkEnd end);

// One tick as the plant reported it in ROBOT_STATE(k), with the support the
// planner gave for the same tick.  Wrenches: world axes, moment about the
// world origin; index 0 left, 1 right.
struct TickRecord {
  long long tick = 0;
  double t = 0.0;                                                          // s
  plant::Wrench foot[2] = {plant::Wrench::Zero(), plant::Wrench::Zero()};  // sole without the toe link
  plant::Wrench toe[2] = {plant::Wrench::Zero(), plant::Wrench::Zero()};   // toe link (zero on flat feet)
  bool foot_contact[2] = {false, false};
  bool toe_contact[2] = {false, false};
  int support = -1;  // walking_plan_t.support (0 double, 1 left, 2 right, 3 standing); -1 none
  double pelvis_z = 0.0;
  // Ground force on a whole foot, toe link included.
  Eigen::Vector3d grf(int side) const { return (foot[side] + toe[side]).head<3>(); }
};

// Wall time by part (s).  messaging = wall - the others: LCM dispatch,
// encoding and decoding outside the nodes' handlers, the lockstep loop.
struct WalkTiming {
  double wall = 0.0;
  double plant = 0.0;       // integrating + building ROBOT_STATE
  double planner = 0.0;     // the planner's ROBOT_STATE handler
  double controller = 0.0;  // the controller's ROBOT_STATE handler
  double recording = 0.0;   // log file and tick records
  double messaging = 0.0;
  long long ticks = 0;
  double simulated = 0.0;  // s
  double real_time_factor() const { return wall > 0 ? simulated / wall : 0.0; }
  double ticks_per_second() const { return wall > 0 ? ticks / wall : 0.0; }
};

struct WalkResult {
  WalkEnd end = WalkEnd::Error;
  plant::RunEnd plant_end = plant::RunEnd::Error;
  std::string message;         // "completed ...", "fell at t=... (pelvis z ...)", "foot slid ... at t=...", an error
  double end_time = 0.0;       // s simulated
  double duration = 0.0;       // s asked for
  double plan_end_time = 0.0;  // s, the planned walk's end (last transfer into rest)
  int planned_steps = 0;       // footsteps, closing step included
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // final pelvis pose
  planner::Foothold feet[2];                               // final sole frames, measured (planner::footholds_from_pose)
  planner::Foothold planned_final[2];                      // the plan's final footholds before any replanning
  planner::Foothold replanned_final[2];  // ... as the planner had them at the end (after touchdown replans)
  int replans = 0;
  std::vector<planner::StepAdjustment> step_adjustments;  // the planner's, in order
  long long controller_fallbacks = 0;
  double max_slide = 0.0;  // m, largest slide of a support foot (plant::SlideWatch)
  std::vector<TickRecord> records;
  WalkTiming timing;

  // m, horizontal: mean of the final feet to the mean of the planned final footholds.
  double final_position_error() const;
  // m, horizontal: one final foot to its planned final foothold.
  double foot_error(int side) const;
};

// The process-style exit code: 0 completed, 3 fell, else the plant's (1 error, 2 a node went silent).
int exit_code(const WalkResult& result);

}  // namespace hallux::walk
