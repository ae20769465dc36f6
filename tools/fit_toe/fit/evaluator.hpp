#pragma once
// Runs simulations for the fit: several at once on separate threads (each
// walk is independent and deterministic), remembering every result so a
// point Ceres asks for twice is simulated once.
#include <map>
#include <mutex>
#include <vector>

#include "fit/residual.hpp"
#include "fit/simulation.hpp"

namespace hallux::fit_toe {

struct Evaluated {
  Simulation sim;
  Eigen::VectorXd r;
  double cost = 0.0;
};

class Evaluator {
 public:
  // jobs <= 0: std::thread::hardware_concurrency().
  Evaluator(SimulationSetup setup, grf::Profile human, ResidualOptions options, int jobs);

  // Results in the order of `springs`; uncached ones run in parallel.
  std::vector<Evaluated> evaluate(const std::vector<ToeSpring>& springs);
  Evaluated evaluate(const ToeSpring& spring) { return evaluate(std::vector<ToeSpring>{spring}).front(); }

  const SimulationSetup& setup() const { return setup_; }
  const grf::Profile& human() const { return human_; }
  int jobs() const { return jobs_; }
  // Counters since the last take_batch_stats(): simulations run and their mean wall time.
  struct Stats {
    int simulations = 0, falls = 0;
    double wall_s = 0.0;  // summed over simulations
  };
  Stats take_stats();
  int total_simulations() const { return total_; }

 private:
  SimulationSetup setup_;
  grf::Profile human_;
  ResidualOptions options_;
  int jobs_;
  std::mutex mutex_;
  std::map<std::pair<double, double>, Evaluated> cache_;
  Stats stats_;
  int total_ = 0;
};

}  // namespace hallux::fit_toe
