// A 0.15 m step up and a 0.15 m drop: both models walk onto the other level,
// their feet end on it where the plan put them, and they stand at full
// height there.  The standing height and the pendulum's height used to be
// measured from z = 0, so on the block the robot crouched by the block's
// height and the toe model sank; off the drop the toe model fell.
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "hallux/terrain/terrain_spec.hpp"
#include "hallux/walk/walk_runner.hpp"
#include "walk_checks.hpp"

namespace hallux {
namespace {

constexpr double kBlock = 0.15;           // m
constexpr double kStandingPelvis = 0.86;  // m above the ground: the paper's walk ends at 0.88

class Step : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(Step, FeetEndOnTheOtherLevelStandingTall) {
  walk::WalkOptions o;
  o.model = std::get<0>(GetParam());
  const double height = std::get<1>(GetParam());
  o.record_ticks = false;
  o.plant.terrain = terrain::parse_terrain("step:1.25:" + std::to_string(height));
  const walk::WalkResult r = walk::run_walk(o);
  ASSERT_NO_FATAL_FAILURE(test::expect_completed_where_planned(r, o.model, height));
  for (int side = 0; side < 2; ++side) {
    EXPECT_GT(r.feet[side].position.x(), 1.25 + 0.1) << o.model << " side " << side << ": past the edge";
    EXPECT_NEAR(r.feet[side].position.z() - r.replanned_final[side].position.z(), 0.0, 0.01)
        << o.model << " side " << side;
  }
  EXPECT_NEAR(r.replanned_final[0].position.z(), height, 0.01) << "the plan puts the last footholds on the other level";
  EXPECT_GT(r.base.translation().z() - height, kStandingPelvis) << o.model << ": standing tall there";
}

INSTANTIATE_TEST_SUITE_P(Models, Step,
                         ::testing::Combine(::testing::Values("toe", "flat"), ::testing::Values(kBlock, -kBlock)),
                         [](const auto& param_info) {
                           return std::get<0>(param_info.param) + (std::get<1>(param_info.param) > 0 ? "_up" : "_down");
                         });

}  // namespace
}  // namespace hallux
