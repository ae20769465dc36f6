// The acceptance test: on a reference made by the simulator itself at
// a known stiffness, the fit finds that stiffness within 10 % from a start 2x
// away.  Long (~10 walks): runs only with HALLUX_FIT_LONG_TESTS=1 (label
// fit_long).  Today it FAILS: the closed-loop walk is chaotic (a 1e-7
// relative change of k changes the stance profile as much as a 4x change;
// tools/fit_toe/README.md), so the cost has no slope to follow.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "fit/fit.hpp"
#include "fit/human_reference.hpp"

namespace hallux::fit_toe {
namespace {

TEST(FitRecovery, FindsTheSyntheticStiffnessWithinTenPercentFromTwiceAway) {
  if (!std::getenv("HALLUX_FIT_LONG_TESTS")) GTEST_SKIP() << "set HALLUX_FIT_LONG_TESTS=1 to run (about 10 walks)";
  walk::WalkOptions w;
  w.gait.steps = 3;
  const SimulationSetup setup = make_simulation_setup(w, 0, {});
  const double k_true = 60.0;
  Evaluator ev(setup, synthetic_reference(setup, {k_true, 0.5}).profile, {}, 0);
  FitOptions o;
  o.start = {2 * k_true, 0.5};
  o.max_iterations = 8;
  const FitResult r = fit_toe_spring(ev, o, &std::cout);
  EXPECT_NEAR(r.fitted.stiffness, k_true, 0.1 * k_true) << "cost " << r.at_start.cost << " -> " << r.at_fitted.cost << "; Ceres: " << r.termination;
}

}  // namespace
}  // namespace hallux::fit_toe
