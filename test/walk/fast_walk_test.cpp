// A fast walk: 0.6 m steps at swing 0.45 s and transfer 0.10 s (~1.1 m/s)
// complete for both models, the feet ending where the plan put them.  With
// its toe points counted at the hinge for the CMP, the toe model could not
// brake past 0.8 m/s and fell at 5 s.
#include <gtest/gtest.h>

#include <string>

#include "hallux/walk/walk_runner.hpp"
#include "walk_checks.hpp"

namespace hallux {
namespace {

walk::WalkOptions fast_walk(const std::string& model) {
  walk::WalkOptions o;
  o.model = model;
  o.record_ticks = false;
  o.gait.step_length = 0.6;
  o.gait.swing_time = 0.45;
  o.gait.transfer_time = 0.10;
  return o;
}

class FastWalk : public ::testing::TestWithParam<std::string> {};

TEST_P(FastWalk, MetrePerSecondStepsCompleteWhereThePlanEnds) {
  const walk::WalkOptions o = fast_walk(GetParam());
  const walk::WalkResult r = walk::run_walk(o);
  ASSERT_NO_FATAL_FAILURE(test::expect_completed_where_planned(r, o.model));
  EXPECT_GT(r.feet[0].position.x(), 5.0 * 0.6 - 0.1) << o.model;
}

INSTANTIATE_TEST_SUITE_P(Models, FastWalk, ::testing::Values("toe", "flat"));

// A human-scaled toe spring (56 N m/rad) stops from the fast walk only with
// its toe links' sole points counted where they are for the CMP: its last
// stance ends with the ICP past the toe hinge, and counted 0.6 of the way
// the CMP could not go far enough to bring it back.
walk::WalkResult fast_soft_toe_walk(double toe_cmp_share) {
  walk::WalkOptions o = fast_walk("toe");
  o.plant.toe_stiffness = 56.0;
  o.controller.balance.walking.toe_cmp_share = toe_cmp_share;
  return walk::run_walk(o);
}

TEST(FastWalkSoftToe, StopsWithTheToePointsCountedWhereTheyAre) {
  const walk::WalkResult r = fast_soft_toe_walk(controller::ControllerParameters{}.balance.walking.toe_cmp_share);
  ASSERT_NO_FATAL_FAILURE(test::expect_completed_where_planned(r, "toe"));
  const walk::WalkResult short_of_place = fast_soft_toe_walk(0.6);
  EXPECT_EQ(short_of_place.end, walk::WalkEnd::Fell) << short_of_place.message;
}

}  // namespace
}  // namespace hallux
