// Longer steps than the paper's: 0.7 m steps at the paper's timing complete
// for both models, the feet ending where the plan put them.  The hand-over
// used to take the trailing foot's load away while the lagging ICP still
// needed it, and both models fell at 0.6 m.
#include <gtest/gtest.h>

#include <string>

#include "hallux/walk/walk_runner.hpp"

namespace hallux {
namespace {

constexpr double kFinalTolerance = 0.05;  // m, as the paper's walk

class LongSteps : public ::testing::TestWithParam<std::string> {};

TEST_P(LongSteps, SeventyCentimetreStepsCompleteWhereThePlanEnds) {
  walk::WalkOptions o;
  o.model = GetParam();
  o.record_ticks = false;
  o.gait.step_length = 0.7;
  const walk::WalkResult r = walk::run_walk(o);
  ASSERT_STREQ(walk::to_string(r.end), "completed") << o.model << ": " << r.message;
  EXPECT_GE(r.end_time, r.plan_end_time + 1.0) << "ran past the plan's end";
  for (int side = 0; side < 2; ++side)
    EXPECT_LT(r.foot_error(side), kFinalTolerance) << o.model << " side " << side << ": " << r.message;
  // 5 steps of 0.7 m from feet together: the plan ends 3.5 m ahead.
  EXPECT_GT(r.feet[0].position.x(), 3.4) << o.model;
  EXPECT_GT(r.base.translation().z(), 0.7) << o.model << ": standing at the end";
}

INSTANTIATE_TEST_SUITE_P(Models, LongSteps, ::testing::Values("toe", "flat"));

}  // namespace
}  // namespace hallux
