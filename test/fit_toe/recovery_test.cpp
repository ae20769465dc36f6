// The fit's acceptance test: on a reference made by the simulator itself at
// a known stiffness, the fit finds that stiffness within 10 % from a start 2x
// away, with the tool's default pipeline (log-grid scan, then Ceres).  Long
// (~30 walks, label fit_long).  The same fit shows identifiability: the
// cost at both ends of the scanned range stands >= 1.25x the fitted cost.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "fit/fit.hpp"
#include "fit/human_reference.hpp"
#include "fit/identifiability.hpp"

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
  // A reference the model can reproduce pins k: both ends of the scan cost
  // well above the fit.
  const std::optional<Identifiability> id = identifiability(r);
  ASSERT_TRUE(id.has_value()) << "the scan walked fewer than two stiffnesses";
  EXPECT_TRUE(id->identified) << "cost at k " << id->lower_k << ": " << id->lower_ratio << "x the fitted, at k "
                              << id->upper_k << ": " << id->upper_ratio << "x";
  std::printf("[ measured ] bound costs %.2fx (k %.0f) and %.2fx (k %.0f) the fitted\n", id->lower_ratio, id->lower_k,
              id->upper_ratio, id->upper_k);
}

}  // namespace
}  // namespace hallux::fit_toe
