// ICP-based step adjustment: a measured ICP far from the reference moves
// the next foothold in the error's direction by a bounded amount, re-aims a
// swing under way smoothly, and restarts the reference from the measured ICP.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "hallux/planner/step_adjustment.hpp"
#include "planner_test_support.hpp"

namespace hallux::planner {
namespace {

GaitParameters adjusting() {
  GaitParameters g;
  g.step_adjust = true;
  return g;
}

const Phase& swing_of(const WalkingPlan& plan, int step) { return plan.phases()[2 * step + 1]; }

TEST(StepAdjust, LargeIcpErrorMovesTheSwingFootTowardsIt) {
  WalkingPlan plan = test::default_plan("toe", adjusting());
  const WalkingPlan original = plan;
  const int step = 2;  // the left foot's second step
  const Phase& swing = swing_of(plan, step);
  const double t = swing.t0 + 0.25;  // 0.45 s of swing left
  const PlanSample before = plan.sample(t);
  const Eigen::Vector2d error(0.02, 0.12);  // pushed to the left and a little forward
  const Eigen::Vector2d measured = before.icp.xi + error;

  const std::optional<StepAdjustment> a = plan.adjust_to_icp(t, measured);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->step, step);
  const Eigen::Vector2d moved = plan.steps()[step].foothold.xy() - original.steps()[step].foothold.xy();
  std::printf("ICP error (%.3f, %.3f) m: step %d moved (%.3f, %.3f) m\n", error.x(), error.y(), step, moved.x(),
              moved.y());
  EXPECT_GT(moved.normalized().dot(error.normalized()), 0.99) << "in the error's direction";
  EXPECT_GT(moved.norm(), error.norm()) << "the error grows until touchdown: the step moves further";
  EXPECT_LE(moved.norm(), plan.setup().adjust.max_shift + 1e-12) << "within reach";
  EXPECT_LT((moved - a->shift).norm(), 1e-12);
  // The rest of the plan moves with it; the feet already down stay.
  for (size_t k = step; k < plan.steps().size(); ++k)
    EXPECT_LT((plan.steps()[k].foothold.xy() - original.steps()[k].foothold.xy() - moved).norm(), 1e-12) << k;
  for (int k = 0; k < step; ++k)
    EXPECT_EQ(plan.steps()[k].foothold.position, original.steps()[k].foothold.position) << k;

  // The reference restarts at the measured ICP, the CMP where it was.
  const PlanSample after = plan.sample(t);
  EXPECT_LT((after.icp.xi - measured).norm(), 1e-12);
  EXPECT_LT((after.icp.cmp - before.icp.cmp).norm(), 1e-9);
  // The swing is re-aimed without a jump, and lands on the moved foothold.
  EXPECT_LT((after.swing.position - before.swing.position).norm(), 1e-12);
  EXPECT_LT((after.swing.velocity - before.swing.velocity).norm(), 1e-9);
  EXPECT_LT((after.swing.acceleration - before.swing.acceleration).norm(), 1e-6);
  const PlanSample landing = plan.sample(swing.t1 - 1e-9);
  EXPECT_LT((landing.swing.position - plan.steps()[step].foothold.position).norm(), 1e-6);
  double largest = 0.0;
  for (double s = t; s + 1e-3 < swing.t1; s += 1e-3)
    largest = std::max(largest, (plan.sample(s + 1e-3).swing.position - plan.sample(s).swing.position).norm());
  EXPECT_LT(largest, 6e-3) << "the re-aimed swing moves smoothly, 1 ms at a time";
  // The reference is continuous from the adjustment on and ends between the moved feet.
  const test::Jumps j = test::max_jumps(plan, t, plan.end_time() + 0.5);
  EXPECT_LT(j.xi, 2e-3);
  EXPECT_LT(j.seam, 1e-5);
}

TEST(StepAdjust, SmallErrorOrAdjustmentOffChangesNothing) {
  WalkingPlan plan = test::default_plan("toe", adjusting());
  const double t = swing_of(plan, 2).t0 + 0.2;
  const Eigen::Vector2d xi = plan.sample(t).icp.xi;
  EXPECT_FALSE(plan.adjust_to_icp(t, xi + Eigen::Vector2d(0.0, 0.04)).has_value());  // under 5 cm
  WalkingPlan off = test::default_plan("toe");
  EXPECT_FALSE(off.adjust_to_icp(t, xi + Eigen::Vector2d(0.0, 0.3)).has_value());
  // Standing before the walk and at rest after it: nothing to move.
  EXPECT_FALSE(plan.adjust_to_icp(0.5, plan.sample(0.5).icp.xi + Eigen::Vector2d(0.3, 0.0)).has_value());
  EXPECT_FALSE(plan.adjust_to_icp(plan.end_time() + 0.1, Eigen::Vector2d(9.0, 9.0)).has_value());
}

TEST(StepAdjust, FootKeepsItsSideOfTheStanceFoot) {
  WalkingPlan plan = test::default_plan("toe", adjusting());
  const int step = 2;  // left foot; the right foot stands
  const double t = swing_of(plan, step).t0 + 0.2;
  const Eigen::Vector2d xi = plan.sample(t).icp.xi;
  ASSERT_TRUE(plan.adjust_to_icp(t, xi + Eigen::Vector2d(0.0, -0.3)).has_value());  // pushed to the right
  const Foothold& stance = plan.feet_before(step)[kRight];
  const Eigen::Vector2d local = Eigen::Rotation2Dd(-stance.yaw) * (plan.steps()[step].foothold.xy() - stance.xy());
  EXPECT_NEAR(local.y(), plan.setup().adjust.min_width, 1e-12) << "as far in as allowed, not across";
}

TEST(StepAdjust, LateInTheSwingTheNextStepMoves) {
  WalkingPlan plan = test::default_plan("toe", adjusting());
  const WalkingPlan original = plan;
  const Phase& swing = swing_of(plan, 2);
  const double t = swing.t1 - 0.1;  // under step_adjust_min_time (0.2 s) left
  const std::optional<StepAdjustment> a = plan.adjust_to_icp(t, plan.sample(t).icp.xi + Eigen::Vector2d(0.1, 0.0));
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->step, 3);
  EXPECT_EQ(plan.steps()[2].foothold.position, original.steps()[2].foothold.position);
  EXPECT_GT(plan.steps()[3].foothold.position.x() - original.steps()[3].foothold.position.x(), 0.1);
}

TEST(StepAdjust, TotalShiftOfAStepStaysWithinReach) {
  GaitParameters g = adjusting();
  g.step_adjust_max = 0.2;
  WalkingPlan plan = test::default_plan("flat", g);
  const WalkingPlan original = plan;
  const Phase& swing = swing_of(plan, 2);
  int adjusted = 0;
  for (double t = swing.t0 + 0.05; t < swing.t0 + 0.4; t += 0.05) {
    // The ICP keeps running away forward, well past what one step can catch.
    if (plan.adjust_to_icp(t, plan.sample(t).icp.xi + Eigen::Vector2d(0.2, 0.0))) ++adjusted;
    const Eigen::Vector2d moved = plan.steps()[2].foothold.xy() - original.steps()[2].foothold.xy();
    EXPECT_LE(moved.norm(), 0.2 + 1e-12) << t;
  }
  EXPECT_GE(adjusted, 1);
  EXPECT_NEAR((plan.steps()[2].foothold.xy() - original.steps()[2].foothold.xy()).norm(), 0.2, 1e-12);
}

TEST(StepAdjust, ShiftRule) {
  // Directly: the error carried to the phase's end, gain, reach.
  StepAdjustOptions o;
  o.max_shift = 1.0;
  o.gain = 0.5;
  Foothold planned, stance;
  planned.side = kLeft;
  planned.position = Eigen::Vector3d(1.0, 0.1, 0.0);
  stance.side = kRight;
  stance.position = Eigen::Vector3d(0.5, -0.1, 0.0);
  const double omega = 3.0;
  const Eigen::Vector2d e(0.05, 0.0);
  const Eigen::Vector2d shift = step_shift(planned, stance, Eigen::Vector2d::Zero(), e, 0.3, omega, o);
  EXPECT_NEAR(shift.x(), 0.5 * std::exp(0.9) * 0.05, 1e-12);
  EXPECT_NEAR(shift.y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace hallux::planner
