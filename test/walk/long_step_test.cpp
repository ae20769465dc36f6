// Longer steps than the paper's: 0.7 and 0.8 m steps at the paper's timing
// complete for both models, the feet ending where the plan put them.  The
// hand-over used to take the trailing foot's load away while the lagging ICP
// still needed it, and both models fell at 0.6 m; with the horizontal
// momentum weighted as the pelvis and swing foot were, both fell at 0.8 m.
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "hallux/walk/walk_runner.hpp"
#include "walk_checks.hpp"

namespace hallux {
namespace {

class LongSteps : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(LongSteps, CompleteWhereThePlanEnds) {
  walk::WalkOptions o;
  o.model = std::get<0>(GetParam());
  const double length = std::get<1>(GetParam());
  o.record_ticks = false;
  o.gait.step_length = length;
  const walk::WalkResult r = walk::run_walk(o);
  ASSERT_NO_FATAL_FAILURE(test::expect_completed_where_planned(r, o.model));
  // 5 steps from feet together: the plan ends 5 step lengths ahead.
  EXPECT_GT(r.feet[0].position.x(), 5.0 * length - 0.1) << o.model;
}

INSTANTIATE_TEST_SUITE_P(Models, LongSteps,
                         ::testing::Combine(::testing::Values("toe", "flat"), ::testing::Values(0.7, 0.8)),
                         [](const auto& param_info) {
                           return std::get<0>(param_info.param) + "_" +
                                  std::to_string(static_cast<int>(std::get<1>(param_info.param) * 100 + 0.5)) + "cm";
                         });

}  // namespace
}  // namespace hallux
