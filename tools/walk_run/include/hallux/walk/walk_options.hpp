#pragma once
// What hallux-walk (and the tests, the benchmark and the toe fit) can ask of
// one in-process walk.  Defaults are the paper's experiment on the toe model.

#include <functional>
#include <string>
#include <vector>

#include "hallux/controller/whole_body_controller.hpp"
#include "hallux/planner/gait_parameters.hpp"
#include "hallux/plant/plant_node.hpp"
#include "hallux/plant/plant_options.hpp"

namespace hallux::walk {

struct WalkOptions {
  std::string model = "toe";       // flat, toe, or a URDF path
  // The toe spring; plant and controller always get the same values.
  double toe_stiffness = 300.0;    // N m/rad
  double toe_damping = 0.5;        // N m s/rad
  planner::GaitParameters gait;    // the paper's by default (planner/README.md)
  double duration = 0.0;           // s of simulated time; 0: the plan's end + settle_time
  double settle_time = 1.5;        // s of standing after the plan's end
  // Fall detection (the plant's): pelvis below fall_height, or a foot the plan
  // has in support sliding more than slide_limit.
  double fall_height = 0.5;        // m (standing: 0.88 m)
  double slide_limit = 0.05;       // m; <= 0 off
  std::vector<plant::ScheduledPush> pushes;
  std::string log_path;            // LCM log of every channel; empty: none
  std::string final_state_path;    // plant::write_final_state file; empty: none
  bool quiet = true;               // false: a progress line every simulated second on stderr
  bool record_ticks = true;        // fill WalkResult::records
  double peer_timeout = 5.0;       // wall s; a node that stops answering ends the run ("error")
  // Everything else of the plant and the controller, as hallux-plant and
  // hallux-controller take it (their model path and toe values are set from
  // the fields above).
  plant::PlantOptions plant;
  controller::ControllerOptions controller;
  // Called with the plant node just before the run and with null after it
  // (a signal handler can then call request_stop()).
  std::function<void(plant::PlantNode*)> on_running;
};

}  // namespace hallux::walk
