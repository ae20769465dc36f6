// Real closed-loop walks (hallux_walk_run, 3 steps, stopped after the middle
// left stance): the robot's profile is a stance, the same spring gives the
// same profile whether run alone or beside another walk on a second thread,
// and a fall is a penalty, not an exception.
#include <gtest/gtest.h>

#include <algorithm>

#include "fit/evaluator.hpp"
#include "grf/reference.hpp"

namespace hallux::fit_toe {
namespace {

SimulationSetup three_steps() {
  walk::WalkOptions w;
  w.gait.steps = 3;
  return make_simulation_setup(w, 0, {});
}

TEST(FitSimulation, SetupPicksTheMiddleLeftStanceAndStopsAfterIt) {
  const SimulationSetup s = three_steps();
  EXPECT_EQ(s.stances_expected, 1);
  EXPECT_GT(s.stance.t_from, 1.0);  // after the standing start
  EXPECT_LT(s.stop_time, 6.35);     // before the plan's end: the closing step is not simulated
  EXPECT_NEAR(s.body_weight_n, 147.674 * 9.81, 2.0);
  walk::WalkOptions two;
  two.gait.steps = 2;
  EXPECT_THROW(make_simulation_setup(two, 0, {}), std::invalid_argument);
}

TEST(FitSimulation, WalkGivesOneStanceDeterministicallyAcrossThreads) {
  Evaluator ev(three_steps(), grf::reference_normal_walking(101), {}, 2);
  // Two walks at once on two threads...
  const std::vector<Evaluated> both = ev.evaluate({ToeSpring{60.0, 0.5}, ToeSpring{45.0, 0.5}});
  ASSERT_TRUE(both[0].sim.walked) << both[0].sim.message;
  const grf::Profile& p = both[0].sim.profile;
  EXPECT_EQ(p.n_stances, 1u);
  EXPECT_GT(p.stance_s_mean, 0.8);  // the robot's stance (~1.2 s) is slower than a human's
  EXPECT_LT(p.stance_s_mean, 1.8);
  const double peak = *std::max_element(p.vertical_mean.begin(), p.vertical_mean.end());
  EXPECT_GT(peak, 0.9);  // it carries the body at some point of the stance
  EXPECT_LT(peak, 3.0);
  // ... and the first again alone: identical, so threads do not disturb each other.
  const Simulation alone = simulate(ev.setup(), ToeSpring{60.0, 0.5});
  ASSERT_TRUE(alone.walked);
  EXPECT_EQ(alone.profile.vertical_mean, p.vertical_mean);
  EXPECT_EQ(alone.profile.fore_aft_mean, p.fore_aft_mean);
  EXPECT_EQ(ev.total_simulations(), 2);
  ev.evaluate(ToeSpring{60.0, 0.5});  // cached
  EXPECT_EQ(ev.total_simulations(), 2);
}

TEST(FitSimulation, FallIsALargeFinitePenalty) {
  SimulationSetup s = three_steps();
  plant::ScheduledPush push;  // far beyond what the controller can take
  push.time = 2.0;
  push.force = Eigen::Vector3d(3000.0, 0.0, 0.0);
  push.duration = 0.2;
  s.walk.pushes = {push};
  Evaluator ev(s, grf::reference_normal_walking(101), {}, 1);
  const Evaluated e = ev.evaluate(ToeSpring{60.0, 0.5});
  EXPECT_FALSE(e.sim.walked);
  EXPECT_LT(e.sim.end_time, s.stop_time);
  // A 600 N s shove either topples the robot or makes the plant diverge on
  // the way down; both must end the walk with a finite penalty.
  EXPECT_TRUE(e.sim.message.find("fell") != std::string::npos ||
              e.sim.message.find("integration failed") != std::string::npos)
      << e.sim.message;
  EXPECT_TRUE(std::isfinite(e.cost));
  EXPECT_GT(e.cost, 1.0);  // a walking profile within 1 BW everywhere costs < 1
}

}  // namespace
}  // namespace hallux::fit_toe
