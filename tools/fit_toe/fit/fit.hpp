#pragma once
// The toe-spring fit: Ceres least squares over ln k (and ln b), with bounds,
// on residuals from closed-loop walks; derivatives by finite differences whose
// simulations run in parallel.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "fit/evaluator.hpp"

namespace hallux::fit_toe {

struct FitOptions {
  ToeSpring start;                                      // first guess
  bool fit_damping = false;                             // else damping stays at start.damping
  double stiffness_min = 30.0, stiffness_max = 3000.0;  // N m/rad
  double damping_min = 0.05, damping_max = 5.0;         // N m s/rad
  // Difference step in ln k / ln b: 0.2 = 20 % of the value.  A walk is a
  // hybrid system (contacts switch on 1 ms ticks, the QP's active set
  // jumps), so its profile is smooth only at scales well above a tick's worth
  // of parameter change: the cost is smooth at +-20 % but rough (~1e-4) at
  // +-5 %, where Ceres stepped back at once (synthetic k = 60: 50.0 found
  // with 0.05 and 0.1, 60.5 with 0.2).
  double log_step = 0.2;
  bool central = true;  // central (2 sims per parameter) or forward (1) differences
  // > 0: a log-spaced grid of this many stiffnesses first (parallel), start at
  // the best.  Needed: the cost is smooth near its minimum but shallow and
  // rough far from it (synthetic k = 60 from 120 without it: Ceres stepped
  // back at once; with 12 points: 62.95, see tools/fit_toe/README.md).  An
  // interior best point is refined by one parabola step (refine_scan).
  int scan = 10;
  int max_iterations = 15;
  double function_tolerance = 1e-3;   // relative cost change that ends the fit
  double parameter_tolerance = 2e-3;  // relative step (in ln) that ends the fit
};

struct FitIteration {
  int iteration = 0;
  ToeSpring spring;
  double cost = 0.0;
  int simulations = 0, falls = 0;
  double seconds_per_simulation = 0.0;
  double wall_s = 0.0;  // since the fit began
};

struct FitResult {
  ToeSpring start, fitted;
  Evaluated at_start, at_fitted;
  std::vector<Evaluated> scan;       // the bracket's points, if any
  std::optional<Evaluated> refined;  // the parabola's vertex through the best three, if evaluated
  std::vector<FitIteration> iterations;
  int simulations = 0;
  double wall_s = 0.0;
  std::string ceres_summary;   // Ceres' one-line report
  std::string termination;     // why Ceres stopped
  bool solver_failed = false;  // Ceres ended in FAILURE (or its callback aborted): no usable fit
};

// Throws std::invalid_argument naming the option when the bounds are empty
// or the start lies outside them (every value already finite and > 0).
void validate(const FitOptions& options);

// Progress (one line per iteration: parameters, cost, time per simulation)
// goes to `progress` when not null.
FitResult fit_toe_spring(Evaluator& evaluator, const FitOptions& options, std::ostream* progress);

}  // namespace hallux::fit_toe
