#include "hallux/walk/walk_runner.hpp"

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "hallux/controller/controller_node.hpp"
#include "hallux/model/kinematics.hpp"
#include "hallux/model/model_files.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/planner/planner_node.hpp"
#include "hallux/planner/walking_plan.hpp"
#include "hallux/plant/final_state.hpp"
#include "hallux/plant/plant_node.hpp"
#include "hallux/plant/terrain_start.hpp"
#include "hallux/walk/bus_log_writer.hpp"
#include "hallux/walk/handler_clock.hpp"
#include "hallux/walk/tick_recorder.hpp"

namespace hallux::walk {

WalkPreview preview_walk(const model::RobotModel& robot, const model::RobotPose& start,
                         const planner::GaitParameters& gait, const terrain::Terrain& terrain) {
  // As PlannerNode::start does it from the first state (at rest: ICP = CoM).
  const std::vector<planner::Foothold> feet = planner::footholds_from_pose(robot, start);
  const Eigen::Vector3d com = model::centre_of_mass(robot, model::forward_kinematics(robot, start.base, start.q));
  const double ground = terrain.flat() ? 0.0 : terrain.height(com.x(), com.y());
  planner::WalkingPlan plan(planner::make_setup(robot, gait, com.z() - ground, terrain), feet, com.head<2>());
  const planner::Foothold initial[2] = {feet[0], feet[1]};
  plan.start(gait.start_delay, planner::make_footsteps(initial, gait));
  WalkPreview p;
  p.end_time = plan.end_time();
  p.steps = static_cast<int>(plan.steps().size());
  p.footsteps = plan.steps();
  p.phases = plan.phases();
  p.terrain_notes = plan.terrain_notes();
  const std::vector<planner::Foothold>& last = plan.feet_before(p.steps);
  for (const planner::Foothold& f : last) p.final_feet[f.side] = f;
  return p;
}

double walk_duration(const WalkOptions& options, const WalkPreview& preview) {
  return options.duration > 0 ? options.duration : preview.end_time + options.settle_time;
}

namespace {

// Plant options as hallux-plant makes them.
plant::PlantOptions plant_options(const WalkOptions& o, const std::string& path) {
  plant::PlantOptions p = o.plant;
  p.model_path = path;
  return p;
}

void copy_footholds(const std::vector<planner::Foothold>& from, planner::Foothold to[2]) {
  for (const planner::Foothold& f : from) to[f.side] = f;
}

}  // namespace

WalkResult run_walk(const WalkOptions& options) {
  options.gait.validate();
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(what);
  };
  require(std::isfinite(options.duration) && options.duration >= 0.0, "walk duration must be finite and >= 0 s");
  require(std::isfinite(options.settle_time) && options.settle_time >= 0.0 && options.settle_time <= 3600.0,
          "walk settle time must be 0..3600 s");
  const model::RobotModel robot = model::load_urdf(model::resolve_model(options.model));
  const model::RobotPose start =
      plant::standing_on_terrain(robot, model::solve_standing_pose(robot, {}).pose, options.plant.terrain);
  const WalkPreview preview = preview_walk(robot, start, options.gait, options.plant.terrain);

  WalkResult result;
  result.duration = walk_duration(options, preview);
  result.plan_end_time = preview.end_time;
  result.planned_steps = preview.steps;
  for (int side = 0; side < 2; ++side)
    result.planned_final[side] = result.replanned_final[side] = preview.final_feet[side];

  lcm::LCM lcm("memq://");
  if (!lcm.good()) throw std::runtime_error("cannot open LCM's memq:// provider");
  plant::Plant plant(robot, plant_options(options, robot.source));

  // Subscription order is dispatch order: the log first (it sees each message
  // as it is handled), then marks around the planner's and the controller's
  // ROBOT_STATE handlers, then the recorder.
  std::unique_ptr<BusLogWriter> log;
  if (!options.log_path.empty())
    log = std::make_unique<BusLogWriter>(lcm, options.log_path,
                                         [&plant] { return static_cast<int64_t>(plant.time() * 1e6 + 0.5); });
  HandlerMark before_planner(lcm, "ROBOT_STATE");
  planner::PlannerNodeOptions planner_options;
  planner_options.gait = options.gait;
  planner_options.terrain = options.plant.terrain;
  planner_options.quiet = options.quiet;
  planner::PlannerNode planner_node(lcm, robot, planner_options);
  HandlerMark before_controller(lcm, "ROBOT_STATE");
  HandlerClock planner_clock(lcm, "ROBOT_STATE", before_planner);
  controller::WalkingController controller(robot, options.controller);
  controller::ControllerNode controller_node(lcm, controller);
  if (!options.observers.empty())
    controller_node.set_observer([&](const controller::RobotStateInput& state) {
      const TickView view{plant, state, controller};
      for (const TickObserver& observe : options.observers) observe(view);
    });
  HandlerClock controller_clock(lcm, "ROBOT_STATE", before_controller);
  TickRecorder recorder(lcm, options.record_ticks, !options.quiet, result.duration);

  plant::PlantNodeOptions node_options;
  node_options.duration = result.duration;
  node_options.wait_for_plan = true;
  node_options.fall_height = options.fall_height;
  node_options.slide_limit = options.slide_limit;
  node_options.pushes = options.pushes;
  node_options.peer_timeout = options.peer_timeout;
  node_options.quiet = true;  // the recorder prints the progress lines
  // memq:// is private to this process, so no other run can be heard; a fixed
  // id keeps the walk's log the same from one run to the next.
  node_options.run_id = 1;
  // memq:// loses nothing: a state sent again would only be a copy in the
  // log, after a stall of the process (a loaded machine) of over 50 ms.
  node_options.resend_after = 60.0;
  plant::PlantNode plant_node(lcm, plant, start, node_options);

  const auto wall_start = std::chrono::steady_clock::now();
  if (options.on_running) options.on_running(&plant_node);
  result.plant_end = plant_node.run();
  if (options.on_running) options.on_running(nullptr);
  // Deliver what the plant published last (its "end" STATUS) to the nodes and the log.
  while (lcm.handleTimeout(0) > 0) {
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  result.end_time = plant.time();
  result.base = plant.pose().base;
  copy_footholds(planner::footholds_from_pose(robot, plant.pose()), result.feet);
  if (const planner::WalkingPlan* plan = planner_node.plan())
    copy_footholds(plan->feet_before(static_cast<int>(plan->steps().size())), result.replanned_final);
  result.replans = planner_node.replans();
  result.step_adjustments = planner_node.adjustments();
  result.controller_fallbacks = controller_node.fallbacks();
  result.max_slide = plant_node.max_slide();
  result.records = std::move(recorder.records());

  WalkTiming& t = result.timing;
  t.wall = wall;
  t.plant = plant_node.timing().step_seconds + plant_node.timing().state_seconds;  // publishing is messaging
  t.planner = planner_clock.seconds();
  t.controller = controller_clock.seconds();
  t.recording = recorder.seconds() + (log ? log->seconds() : 0.0);
  t.messaging = std::max(0.0, wall - t.plant - t.planner - t.controller - t.recording);
  t.ticks = plant.tick();
  t.simulated = plant.time();

  char line[400];
  switch (result.plant_end) {
    case plant::RunEnd::Finished:
      result.end = WalkEnd::Completed;
      std::snprintf(line, sizeof line,
                    "t=%.3f s (plan ends %.3f s, %d steps): feet %.3f / %.3f m from the planned final "
                    "footholds, pelvis z %.3f m",
                    result.end_time, result.plan_end_time, result.planned_steps, result.foot_error(0),
                    result.foot_error(1), result.base.translation().z());
      result.message = line;
      break;
    case plant::RunEnd::Fell:
      result.end = WalkEnd::Fell;
      result.message = plant_node.end_message();
      break;
    default:
      result.end = WalkEnd::Error;
      result.message = std::string(plant::to_string(result.plant_end)) + ": " + plant_node.end_message();
  }
  if (!options.final_state_path.empty()) plant::write_final_state_file(plant, options.final_state_path);
  return result;
}

}  // namespace hallux::walk
