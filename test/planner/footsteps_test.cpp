// The default footstep plan: the paper's five 0.5 m steps, left first,
// alternating, plus a closing step that brings the feet together.
#include <gtest/gtest.h>

#include "planner_test_support.hpp"

namespace hallux::planner {
namespace {

TEST(Footsteps, PaperGaitFiveStepsAndClosingStep) {
  const test::Standing& s = test::standing("toe");
  // Standing feet: 0.20 m apart, side by side.
  EXPECT_NEAR(s.feet[0].position.y() - s.feet[1].position.y(), 0.20, 1e-6);
  const Foothold initial[2] = {s.feet[0], s.feet[1]};
  const GaitParameters gait;
  const std::vector<Footstep> steps = make_footsteps(initial, gait);
  ASSERT_EQ(steps.size(), 6u);
  const double x0 = 0.5 * (s.feet[0].position.x() + s.feet[1].position.x());
  for (size_t k = 0; k < steps.size(); ++k) {
    const Footstep& st = steps[k];
    EXPECT_EQ(st.foothold.side, k % 2 == 0 ? kLeft : kRight) << "step " << k;
    const double expected_x = x0 + 0.5 * std::min<double>(k + 1, 5);
    EXPECT_NEAR(st.foothold.position.x(), expected_x, 1e-9) << "step " << k;
    EXPECT_NEAR(st.foothold.position.y(), s.feet[st.foothold.side].position.y(), 1e-6);
    EXPECT_NEAR(st.foothold.yaw, 0.0, 1e-6);
    EXPECT_DOUBLE_EQ(st.swing_height, 0.15);
    EXPECT_DOUBLE_EQ(st.swing_time, 0.70);
    EXPECT_DOUBLE_EQ(st.transfer_time, k == 0 ? gait.initial_transfer_time : 0.25);
  }
  // Successive footholds of opposite feet 0.5 m apart along x.
  for (size_t k = 1; k < 5; ++k)
    EXPECT_NEAR(steps[k].foothold.position.x() - steps[k - 1].foothold.position.x(), 0.5, 1e-9);
  // Closing step: the feet end side by side at the stance width.
  const Foothold& a = steps[4].foothold;
  const Foothold& b = steps[5].foothold;
  EXPECT_NE(a.side, b.side);
  EXPECT_NEAR(a.position.x(), b.position.x(), 1e-9);
  EXPECT_NEAR(std::abs(a.position.y() - b.position.y()), 0.20, 1e-6);
}

TEST(Footsteps, OptionsChangeThePlan) {
  const test::Standing& s = test::standing("flat");
  const Foothold initial[2] = {s.feet[0], s.feet[1]};
  GaitParameters gait;
  gait.steps = 3;
  gait.step_length = 0.3;
  gait.first_side = kRight;
  gait.closing_step = false;
  const auto steps = make_footsteps(initial, gait);
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].foothold.side, kRight);
  EXPECT_EQ(steps[1].foothold.side, kLeft);
  EXPECT_NEAR(steps[2].foothold.position.x() - steps[0].foothold.position.x(), 0.6, 1e-9);
}

TEST(Footsteps, MoveWithIsARigidGroundMotion) {
  Foothold from, to, f;
  from.position = {1, 0, 0};
  to.position = {1.1, 0.05, 0.01};
  to.yaw = 0.1;
  f.position = {1.5, 0.2, 0};
  const Foothold g = move_with(f, from, to);
  EXPECT_NEAR((g.xy() - to.xy()).norm(), (f.xy() - from.xy()).norm(), 1e-12);
  EXPECT_NEAR(g.yaw, 0.1, 1e-12);
  EXPECT_NEAR(g.position.z(), 0.01, 1e-12);
}

}  // namespace
}  // namespace hallux::planner
