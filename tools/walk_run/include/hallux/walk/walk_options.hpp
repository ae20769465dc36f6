#pragma once
// What hallux-walk (and the tests, the benchmark and the toe fit) can ask of
// one in-process walk.  Defaults are the paper's experiment on the toe model.

#include <functional>
#include <string>
#include <vector>

#include "hallux/controller/controller_parameters.hpp"
#include "hallux/controller/walking_controller.hpp"
#include "hallux/planner/gait_parameters.hpp"
#include "hallux/plant/plant.hpp"
#include "hallux/plant/plant_node.hpp"
#include "hallux/plant/plant_options.hpp"

namespace hallux::walk {

// What an observer sees each tick k, once the controller has answered
// ROBOT_STATE(k) and before the plant integrates the tick: the plant at tick
// k, the state the controller decoded, and the controller with its output,
// walking status and QP diagnostics of the tick.
struct TickView {
  const plant::Plant& plant;
  const controller::RobotStateInput& state;
  const controller::WalkingController& controller;
};
using TickObserver = std::function<void(const TickView&)>;

struct WalkOptions {
  std::string model = "toe";     // flat, toe, or a URDF path
  planner::GaitParameters gait;  // the paper's by default (planner/README.md)
  double duration = 0.0;         // s of simulated time; 0: the plan's end + settle_time
  double settle_time = 1.5;      // s of standing after the plan's end
  // Fall detection (the plant's): pelvis below fall_height, or a foot the plan
  // has in support sliding more than slide_limit.
  double fall_height = 0.5;   // m (standing: 0.88 m)
  double slide_limit = 0.05;  // m; <= 0 off
  std::vector<plant::ScheduledPush> pushes;
  std::string log_path;          // LCM log of every channel; empty: none
  std::string final_state_path;  // plant::write_final_state file; empty: none
  bool quiet = true;             // false: a progress line every simulated second on stderr
  bool record_ticks = true;      // fill WalkResult::records
  double peer_timeout = 5.0;     // wall s; a node that stops answering ends the run ("error")
  // The plant (its model path is set from `model`; the toe spring is
  // plant.toe_stiffness / plant.toe_damping, which the controller reads from
  // ROBOT_STATE) and the controller, as hallux-plant and hallux-controller
  // take them.
  plant::PlantOptions plant;
  controller::ControllerParameters controller;
  // Called with the plant node just before the run and with null after it
  // (a signal handler can then call request_stop()).
  std::function<void(plant::PlantNode*)> on_running;
  // Called every tick (tracing, benchmarks); they must not change the run.
  std::vector<TickObserver> observers;
};

}  // namespace hallux::walk
