// A push mid-walk that fells the walk on its planned footholds is recovered
// when the planner moves the next footholds with the ICP error (the gait key
// step_adjust): 175 N for 0.2 s sideways on the pelvis at t = 4 s, the
// toe model, both directions (150 N no longer fells the planned steps).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "hallux/walk/walk_runner.hpp"

namespace hallux {
namespace {

walk::WalkResult pushed_walk(double lateral_force, bool step_adjust) {
  walk::WalkOptions o;
  o.model = "toe";
  o.record_ticks = false;
  plant::ScheduledPush push;
  push.time = 4.0;
  push.duration = 0.2;
  push.force = Eigen::Vector3d(0.0, lateral_force, 0.0);
  o.pushes.push_back(push);
  o.gait.step_adjust = step_adjust;
  return walk::run_walk(o);
}

class PushRecovery : public ::testing::TestWithParam<double> {};

TEST_P(PushRecovery, SidewaysPushFellsThePlannedStepsAndAnAdjustedStepRecoversIt) {
  const double force = GetParam();
  const walk::WalkResult planned = pushed_walk(force, false);
  EXPECT_STREQ(walk::to_string(planned.end), "fell") << force << " N: " << planned.message;
  const walk::WalkResult adjusted = pushed_walk(force, true);
  ASSERT_STREQ(walk::to_string(adjusted.end), "completed") << force << " N: " << adjusted.message;
  ASSERT_FALSE(adjusted.step_adjustments.empty()) << "recovered without moving a step";
  double sideways = 0.0;  // the largest step move along the push
  for (const planner::StepAdjustment& a : adjusted.step_adjustments)
    sideways = std::max(sideways, a.total.y() * (force > 0 ? 1.0 : -1.0));
  // The planner moves the step by the ICP's error past its margin: 12 cm
  // for the push towards the left, 5 cm towards the right.
  EXPECT_GT(sideways, 0.03) << "a step moved at least 3 cm the way the push went";
  EXPECT_GT(adjusted.base.translation().z(), 0.7) << "standing at the end";
  // The feet end beside each other, pushed towards the push.
  EXPECT_LT(std::abs(adjusted.feet[0].position.x() - adjusted.feet[1].position.x()), 0.1);
}

INSTANTIATE_TEST_SUITE_P(Lateral, PushRecovery, ::testing::Values(175.0, -175.0));

}  // namespace
}  // namespace hallux
