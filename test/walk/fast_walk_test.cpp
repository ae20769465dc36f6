// A fast walk: 0.6 m steps at swing 0.45 s and transfer 0.10 s (~1.1 m/s)
// complete for both models, the feet ending where the plan put them.  With
// its toe points counted at the hinge for the CMP, the toe model could not
// brake past 0.8 m/s and fell at 5 s.
#include <gtest/gtest.h>

#include <string>

#include "hallux/walk/walk_runner.hpp"

namespace hallux {
namespace {

constexpr double kFinalTolerance = 0.05;  // m, as the paper's walk

class FastWalk : public ::testing::TestWithParam<std::string> {};

TEST_P(FastWalk, MetrePerSecondStepsCompleteWhereThePlanEnds) {
  walk::WalkOptions o;
  o.model = GetParam();
  o.record_ticks = false;
  o.gait.step_length = 0.6;
  o.gait.swing_time = 0.45;
  o.gait.transfer_time = 0.10;
  const walk::WalkResult r = walk::run_walk(o);
  ASSERT_STREQ(walk::to_string(r.end), "completed") << o.model << ": " << r.message;
  EXPECT_GE(r.end_time, r.plan_end_time + 1.0) << "ran past the plan's end";
  for (int side = 0; side < 2; ++side)
    EXPECT_LT(r.foot_error(side), kFinalTolerance) << o.model << " side " << side << ": " << r.message;
  EXPECT_GT(r.feet[0].position.x(), 5.0 * 0.6 - 0.1) << o.model;
  EXPECT_GT(r.base.translation().z(), 0.7) << o.model << ": standing at the end";
}

INSTANTIATE_TEST_SUITE_P(Models, FastWalk, ::testing::Values("toe", "flat"));

}  // namespace
}  // namespace hallux
