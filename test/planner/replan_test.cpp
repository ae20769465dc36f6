// Replanning: a touchdown away from the planned foothold moves the rest of the
// plan with it and the ICP reference stays continuous; a new footstep list
// mid-walk does the same.
#include <gtest/gtest.h>

#include "planner_test_support.hpp"

namespace hallux::planner {
namespace {

constexpr double kMaxXiStep = 2e-3, kMaxXiDotStep = 0.02, kMaxSeam = 1e-5;  // per 1 ms, as in icp_test

const Phase& transfer_before(const WalkingPlan& plan, int step) {
  for (const Phase& ph : plan.phases())
    if (ph.type == PhaseType::Transfer && ph.step == step) return ph;
  throw std::runtime_error("no such transfer");
}

TEST(Replan, ShiftedTouchdownKeepsTheIcpContinuous) {
  WalkingPlan plan = test::default_plan("toe");
  const WalkingPlan original = plan;                                  // the plan as it was, for the moved footholds
  const int landed = 1;                                               // the right foot's first step
  const double t_now = transfer_before(plan, landed + 1).t0 + 0.004;  // seen a few ticks after touchdown
  Foothold measured = plan.steps()[landed].foothold;
  measured.position += Eigen::Vector3d(-0.06, 0.03, 0.005);  // short, outwards, a bit high
  measured.yaw += 0.05;
  const IcpSample before = plan.sample(t_now).icp;
  plan.touchdown(landed, measured, t_now);

  // Continuous at the replan instant and everywhere after.
  const IcpSample after = plan.sample(t_now).icp;
  EXPECT_LT((after.xi - before.xi).norm(), 1e-12);
  EXPECT_LT((after.xi_dot - before.xi_dot).norm(), 1e-9);
  // From the replan on (the step into t_now is checked above: old vs new plan).
  const test::Jumps j = test::max_jumps(plan, t_now, plan.end_time() + 0.5);
  std::printf("after replan: largest 1 ms step xi %.3g m, xi_dot %.3g m/s, trapezoid residual %.3g m\n", j.xi, j.xi_dot,
              j.seam);
  EXPECT_LT(j.xi, kMaxXiStep);
  EXPECT_LT(j.xi_dot, kMaxXiDotStep);
  EXPECT_LT(j.seam, kMaxSeam);

  // The measured foothold is taken and the later ones move with it.
  EXPECT_LT((plan.steps()[landed].foothold.position - measured.position).norm(), 1e-12);
  for (size_t k = landed + 1; k < plan.steps().size(); ++k) {
    const Foothold expected = move_with(original.steps()[k].foothold, original.steps()[landed].foothold, measured);
    EXPECT_LT((plan.steps()[k].foothold.position - expected.position).norm(), 1e-12) << k;
    EXPECT_EQ(plan.steps()[k].foothold.side, original.steps()[k].foothold.side);
  }
  // Still obeys eq. 3 in the join, and still ends at rest between the (moved) feet.
  const double omega = plan.setup().omega, h = 1e-6;
  for (double t = t_now + 1e-3; t < t_now + 0.2; t += 0.005) {
    const Eigen::Vector2d fd = (plan.sample(t + h).icp.xi - plan.sample(t - h).icp.xi) / (2 * h);
    const IcpSample s = plan.sample(t).icp;
    EXPECT_LT((fd - omega * (s.xi - s.cmp)).norm(), 1e-5) << t;
  }
  const auto& feet = plan.feet_before(static_cast<int>(plan.steps().size()));
  const PlanSample end = plan.sample(plan.end_time() + 1.0);
  EXPECT_LT((end.icp.xi - 0.5 * (feet[0].xy() + feet[1].xy())).norm(), 1e-6);
}

TEST(Replan, NewFootstepsMidWalkKeepTheIcpContinuous) {
  WalkingPlan plan = test::default_plan("flat");
  const double t_now = 0.5 * (plan.phases()[3].t0 + plan.phases()[3].t1);  // swinging step 1
  ASSERT_EQ(plan.phases()[3].type, PhaseType::Swing);
  std::vector<Footstep> turn;
  Footstep s = plan.steps()[2];
  s.foothold.position.y() += 0.1;
  s.foothold.yaw = 0.2;
  turn.push_back(s);
  s.foothold.side = kRight;
  s.foothold.position.y() -= 0.2;
  turn.push_back(s);
  const IcpSample before = plan.sample(t_now).icp;
  plan.set_steps(t_now, turn, true);
  ASSERT_EQ(plan.steps().size(), 4u);  // steps 0 and 1 (swinging) kept, two new
  EXPECT_LT((plan.sample(t_now).icp.xi - before.xi).norm(), 1e-12);
  EXPECT_LT((plan.sample(t_now).icp.xi_dot - before.xi_dot).norm(), 1e-9);
  const test::Jumps j = test::max_jumps(plan, t_now, plan.end_time() + 0.5);
  EXPECT_LT(j.xi, kMaxXiStep);
  EXPECT_LT(j.xi_dot, kMaxXiDotStep);
  EXPECT_LT(j.seam, kMaxSeam);
  EXPECT_LT(plan.sample(plan.end_time() + 1.0).icp.xi_dot.norm(), 1e-6);
}

TEST(Replan, StepsAfterTheWalkStartANewOne) {
  WalkingPlan plan = test::default_plan("flat");
  const double t_now = plan.end_time() + 1.0;
  Footstep s = plan.steps().back();
  s.foothold.side = kLeft;
  s.foothold.position.x() += 0.3;
  s.foothold.position.y() = plan.feet_before(6)[kLeft].position.y();
  plan.set_steps(t_now, {s}, false);
  ASSERT_EQ(plan.steps().size(), 1u);
  EXPECT_DOUBLE_EQ(plan.start_time(), t_now);
  const test::Jumps j = test::max_jumps(plan, t_now - 0.1, plan.end_time() + 0.5);
  EXPECT_LT(j.xi, kMaxXiStep);
  EXPECT_LT(j.xi_dot, kMaxXiDotStep);
  EXPECT_LT(j.seam, kMaxSeam);
}

}  // namespace
}  // namespace hallux::planner
