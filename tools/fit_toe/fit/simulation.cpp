#include "fit/simulation.hpp"

#include <chrono>
#include <stdexcept>

#include "hallux/model/model_files.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/walk/walk_runner.hpp"

namespace hallux::fit_toe {

SimulationSetup make_simulation_setup(walk::WalkOptions walk, int side, const RobotStanceOptions& stance) {
  walk.gait.validate();
  const model::RobotModel robot = model::load_urdf(model::resolve_model(walk.model));
  const model::StandingPoseResult standing = model::solve_standing_pose(robot, {});
  const walk::WalkPreview preview = walk::preview_walk(robot, standing.pose, walk.gait);

  // Swings of this foot, closing step excluded (its stance ends standing).
  std::vector<const planner::Phase*> swings;
  const int last_step = static_cast<int>(preview.footsteps.size()) - 1;
  for (const planner::Phase& p : preview.phases)
    if (p.type == planner::PhaseType::Swing && p.step < last_step &&
        preview.footsteps[static_cast<std::size_t>(p.step)].foothold.side == side)
      swings.push_back(&p);
  if (swings.size() < 2)
    throw std::invalid_argument(
        "the gait has no complete " + std::string(side == 0 ? "left" : "right") +
        "-foot stance between two of its swings; use at least 3 steps (steps=" + std::to_string(walk.gait.steps) + ")");

  SimulationSetup s;
  s.side = side;
  s.stance = stance;
  // Measured touchdown and lift-off stray from the plan by tens of ms
  // (early landing, toe-off tail), hence the margins.
  s.stance.t_from = swings.front()->t1 - 0.2;
  s.stance.t_to = swings.back()->t0 + 0.4;
  s.stop_time = s.stance.t_to + 0.1;
  s.stances_expected = static_cast<int>(swings.size()) - 1;
  s.body_weight_n = robot.total_mass() * grf::kGravity;
  walk.duration = s.stop_time;
  walk.quiet = true;
  walk.record_ticks = true;
  walk.log_path.clear();
  walk.final_state_path.clear();
  s.walk = walk;
  return s;
}

Simulation simulate(const SimulationSetup& setup, const ToeSpring& spring) {
  const auto t0 = std::chrono::steady_clock::now();
  walk::WalkOptions o = setup.walk;
  o.plant.toe_stiffness = spring.stiffness;
  o.plant.toe_damping = spring.damping;
  const walk::WalkResult r = walk::run_walk(o);

  Simulation sim;
  sim.spring = spring;
  sim.end_time = r.end_time;
  sim.stop_time = setup.stop_time;
  sim.message = std::string(walk::to_string(r.end)) + ": " + r.message;
  if (r.end == walk::WalkEnd::Completed) {
    const std::vector<grf::Stance> stances = robot_stances(r.records, setup.side, setup.body_weight_n, setup.stance);
    if (stances.empty()) {
      sim.message = "walked, but no stance of the foot lay within " + std::to_string(setup.stance.t_from) + "-" +
                    std::to_string(setup.stance.t_to) + " s";
    } else {
      sim.profile = grf::average(stances);
      sim.walked = true;
    }
  }
  sim.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sim;
}

}  // namespace hallux::fit_toe
