#pragma once
// The whole walk in one process over memq://: plant::PlantNode around the
// Simbody plant, planner::PlannerNode and controller::ControllerNode around
// controller::WholeBodyController -- the nodes hallux-plant, hallux-planner and
// hallux-controller run -- in deterministic lockstep (the plant waits for the
// command and the plan of every tick).  Built as the processes build them, so
// the run ends in the same state as
//   tools/hallux --model M --plant-args "--wait-for-plan ..." plant planner controller.

#include "hallux/model/robot_model.hpp"
#include "hallux/model/robot_pose.hpp"
#include "hallux/planner/walking_plan.hpp"
#include "hallux/terrain/terrain.hpp"
#include "hallux/walk/walk_options.hpp"
#include "hallux/walk/walk_result.hpp"

namespace hallux::walk {

// The plan the planner will make from the standing posture, without running
// anything: when it ends and where the feet end up.
struct WalkPreview {
  double end_time = 0.0;  // s
  int steps = 0;          // closing step included
  planner::Foothold final_feet[2];
  std::vector<planner::Footstep> footsteps;  // closing step included
  std::vector<planner::Phase> phases;  // transfers and swings with their times (the toe fit picks stances from them)
  std::vector<std::string> terrain_notes;  // planner::WalkingPlan::terrain_notes()
};
WalkPreview preview_walk(const model::RobotModel& robot, const model::RobotPose& start,
                         const planner::GaitParameters& gait, const terrain::Terrain& terrain = {});

// Runs the walk.  Bad options (unknown model, bad gait, a push on an unknown
// body, an unwritable log) throw std::exception naming the problem; a walk that
// fails does not throw, it says how it ended in the result.
WalkResult run_walk(const WalkOptions& options);

// The duration run_walk uses for these options (s).
double walk_duration(const WalkOptions& options, const WalkPreview& preview);

}  // namespace hallux::walk
