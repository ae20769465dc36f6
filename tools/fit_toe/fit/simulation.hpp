#pragma once
// One candidate toe spring -> one closed-loop walk (hallux_walk_run: plant,
// planner and controller in one process, deterministic) -> the robot's
// averaged stance profile of the chosen foot.
#include <string>

#include "fit/robot_profile.hpp"
#include "grf/profile.hpp"
#include "hallux/walk/walk_options.hpp"

namespace hallux::fit_toe {

// The plant's default spring unless given.
struct ToeSpring {
  double stiffness = plant::PlantOptions{}.toe_stiffness;  // N m/rad
  double damping = plant::PlantOptions{}.toe_damping;      // N m s/rad
};

// What every simulation of a fit shares: the walk (model, gait, falls), the
// foot, the stance window and when to stop.
struct SimulationSetup {
  walk::WalkOptions walk;  // duration is set to stop_time
  int side = 0;            // 0 left, 1 right
  RobotStanceOptions stance;
  double body_weight_n = 0.0;
  double stop_time = 0.0;  // s: the last stance used has ended (the rest of the plan is not simulated)
  int stances_expected = 0;
};

// The walk's middle stances of `side`: from the landing of its first swing to
// the lift-off of its last swing before the closing step; the first (standing)
// and the last (ends standing) stances are left out.  Throws
// std::invalid_argument naming the gait when it has no such stance (fewer
// than 3 steps).
SimulationSetup make_simulation_setup(walk::WalkOptions walk, int side, const RobotStanceOptions& stance);

struct Simulation {
  ToeSpring spring;
  bool walked = false;     // no fall up to stop_time and at least one stance found
  std::string message;     // how the walk ended, or why no stance was found
  double end_time = 0.0;   // s simulated
  double stop_time = 0.0;  // s asked for
  grf::Profile profile;    // valid when walked
  double wall_s = 0.0;
};

// Never throws for a walk that fails (that is a result); bad options throw.
Simulation simulate(const SimulationSetup& setup, const ToeSpring& spring);

}  // namespace hallux::fit_toe
