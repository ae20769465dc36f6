#pragma once
// The measurements behind hallux-bench-plant.

#include <string>
#include <vector>

#include "hallux/plant/plant_options.hpp"

namespace hallux::bench {

struct BenchOptions {
  std::string model = "flat";  // flat, toe or a URDF path
  double seconds = 5.0;        // simulated, after the settling second
  double settle = 0.5;         // simulated s run before timing (contact settling)
  plant::PlantOptions plant;   // integrator step etc.; model_path is filled in
};

// Percentiles of per-tick costs, microseconds.
struct Timing {
  double p50 = 0.0, p99 = 0.0, mean = 0.0, max = 0.0;
};
Timing summarise(std::vector<double> us);

struct InProcessResult {
  double integrator_step = 0.0;                  // s
  double sim_seconds = 0.0, wall_seconds = 0.0;  // step + fill_state + hold law
  Timing step, fill_state;
  double worst_slip = 0.0, worst_drift = 0.0;  // m, same measures as the standing test
};

// Plant::step under the joint hold plus one fill_state per tick, as the node does.
InProcessResult run_in_process(const BenchOptions& options);

struct NodeResult {
  double sim_seconds = 0.0, wall_seconds = 0.0;
  bool finished = false;
};

// The same standing run through PlantNode (lockstep) + HoldNode over memq://.
NodeResult run_node_loop(const BenchOptions& options);

// Torque-change check: a tick with torques A then one with B must give the
// same state whether or not fill_state ran in between and in a fresh Plant,
// and must differ from A then A (a stale force would make them equal).
// Returns an empty string when all hold, else what failed.
std::string check_torque_changes(const BenchOptions& options);

}  // namespace hallux::bench
