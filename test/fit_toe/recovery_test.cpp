// The acceptance test: on a reference made by the simulator itself at
// a known stiffness, the fit finds that stiffness within 10 % from a start 2x
// away, with the tool's default pipeline (log-grid scan, then Ceres).  Long
// (~30 walks, label fit_long).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "fit/fit.hpp"
#include "fit/human_reference.hpp"

namespace hallux::fit_toe {
namespace {

TEST(FitRecovery, FindsTheSyntheticStiffnessWithinTenPercentFromTwiceAway) {
  walk::WalkOptions w;
  w.gait.steps = 3;
  const SimulationSetup setup = make_simulation_setup(w, 0, {});
  const double k_true = 60.0;
  Evaluator ev(setup, synthetic_reference(setup, {k_true, 0.5}).profile, {}, 0);
  FitOptions o;
  o.start = {2 * k_true, 0.5};
  o.max_iterations = 8;
  const FitResult r = fit_toe_spring(ev, o, &std::cout);
  EXPECT_NEAR(r.fitted.stiffness, k_true, 0.1 * k_true)
      << "cost " << r.at_start.cost << " -> " << r.at_fitted.cost << "; Ceres: " << r.termination;
}

}  // namespace
}  // namespace hallux::fit_toe
