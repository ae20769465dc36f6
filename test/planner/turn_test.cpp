// Turning (gait key turn_deg): each step turns the heading, the footholds
// follow an arc, the CMP way-points turn with their feet, and a left turn is
// the mirror image of a right one.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "hallux/planner/config_file.hpp"
#include "planner_test_support.hpp"

namespace hallux::planner {
namespace {

constexpr double kDeg = M_PI / 180.0;

GaitParameters turning(double deg, int first_side) {
  GaitParameters g;
  g.turn_deg = deg;
  g.first_side = first_side;
  return g;
}

TEST(Turning, EachStepTurnsTheHeadingAlongAnArc) {
  for (double deg : {15.0, -15.0, 25.0}) {
    SCOPED_TRACE(deg);
    const GaitParameters g = turning(deg, kLeft);
    const WalkingPlan plan = test::default_plan("toe", g);
    const std::vector<Footstep>& steps = plan.steps();
    ASSERT_EQ(steps.size(), static_cast<size_t>(g.steps + 1));
    const auto& initial = plan.feet_before(0);
    const double width = (initial[0].xy() - initial[1].xy()).norm();
    Eigen::Vector2d centre = 0.5 * (initial[0].xy() + initial[1].xy());
    for (int i = 0; i < g.steps; ++i) {
      const Foothold& f = steps[i].foothold;
      EXPECT_NEAR(f.yaw, (i + 1) * deg * kDeg, 1e-12) << i;
      // The point between the feet, half the width across the foot's heading.
      const Eigen::Vector2d across(-std::sin(f.yaw), std::cos(f.yaw));
      const Eigen::Vector2d c = f.xy() - (f.side == kLeft ? 0.5 : -0.5) * width * across;
      EXPECT_NEAR((c - centre).norm(), g.step_length, 1e-9) << i;  // a chord of step_length
      const Eigen::Vector2d chord = (c - centre).normalized();
      EXPECT_NEAR(std::atan2(chord.y(), chord.x()), (i + 0.5) * deg * kDeg, 1e-9) << i;
      centre = c;
    }
    // The closing step stands beside the last, with its heading.
    const Foothold &last = steps[g.steps - 1].foothold, &closing = steps[g.steps].foothold;
    EXPECT_NEAR(closing.yaw, last.yaw, 1e-12);
    EXPECT_NEAR(std::abs((Eigen::Rotation2Dd(-last.yaw) * (closing.xy() - last.xy())).y()), width, 1e-9);
    EXPECT_NEAR((Eigen::Rotation2Dd(-last.yaw) * (closing.xy() - last.xy())).x(), 0.0, 1e-9);
  }
}

TEST(Turning, CmpWayPointsTurnWithTheirFoot) {
  const WalkingPlan plan = test::default_plan("toe", turning(20.0, kLeft));
  const FootCmpOffsets& cmp = plan.setup().cmp[0];
  for (const Phase& ph : plan.phases()) {
    if (ph.type != PhaseType::Swing) continue;
    // In a swing the CMP runs from entry to exit on the stance foot, turned by its yaw.
    const int stance_side = other(plan.steps()[ph.step].foothold.side);
    const Foothold& stance = plan.feet_before(ph.step)[stance_side];
    const Eigen::Rotation2Dd R(stance.yaw);
    const FootCmpOffsets& c = plan.setup().cmp[stance_side];
    EXPECT_LT((plan.sample(ph.t0 + 1e-9).icp.cmp - (stance.xy() + R * c.entry)).norm(), 1e-6) << ph.step;
    EXPECT_LT((plan.sample(ph.t1 - 1e-9).icp.cmp - (stance.xy() + R * c.exit)).norm(), 1e-6) << ph.step;
  }
  // Entry and exit lie on the foot's centre line: exit - entry points along the foot.
  const Foothold& f = plan.steps()[2].foothold;
  const Eigen::Vector2d d = plan.exit_cmp(f) - plan.entry_cmp(f);
  EXPECT_NEAR(std::atan2(d.y(), d.x()), f.yaw, 1e-9);
  EXPECT_GT(d.norm(), 0.5 * (cmp.exit - cmp.entry).norm());
}

TEST(Turning, IcpReferenceIsSmoothAndEndsBetweenTheTurnedFeet) {
  const WalkingPlan plan = test::default_plan("flat", turning(15.0, kLeft));
  const test::Jumps j = test::max_jumps(plan, 0.0, plan.end_time() + 0.5);
  EXPECT_LT(j.xi, 2e-3);
  EXPECT_LT(j.xi_dot, 0.02);
  EXPECT_LT(j.seam, 1e-5);
  const auto& feet = plan.feet_before(static_cast<int>(plan.steps().size()));
  EXPECT_LT((plan.sample(plan.end_time() + 1.0).icp.xi - 0.5 * (feet[0].xy() + feet[1].xy())).norm(), 1e-9);
}

TEST(Turning, LeftTurnMirrorsRightTurn) {
  // Left first turning left against right first turning right: mirror images in y.
  const WalkingPlan left = test::default_plan("toe", turning(15.0, kLeft));
  const WalkingPlan right = test::default_plan("toe", turning(-15.0, kRight));
  ASSERT_EQ(left.steps().size(), right.steps().size());
  for (size_t k = 0; k < left.steps().size(); ++k) {
    const Foothold &a = left.steps()[k].foothold, &b = right.steps()[k].foothold;
    EXPECT_EQ(a.side, other(b.side));
    EXPECT_NEAR(a.position.x(), b.position.x(), 1e-4) << k;
    EXPECT_NEAR(a.position.y(), -b.position.y(), 1e-4) << k;
    EXPECT_NEAR(a.yaw, -b.yaw, 1e-12) << k;
  }
  for (double t = 0.5; t < left.end_time() + 0.5; t += 0.05) {
    const IcpSample a = left.sample(t).icp, b = right.sample(t).icp;
    EXPECT_NEAR(a.xi.x(), b.xi.x(), 1e-3) << t;
    EXPECT_NEAR(a.xi.y(), -b.xi.y(), 1e-3) << t;
  }
}

TEST(Turning, StraightPlanIsUnchangedAndTurnIsBounded) {
  // turn_deg = 0 keeps the straight closed form: footholds on the line, exactly.
  const WalkingPlan plan = test::default_plan("toe");
  const auto& initial = plan.feet_before(0);
  const Eigen::Vector3d mid = 0.5 * (initial[0].position + initial[1].position);
  for (size_t k = 0; k + 1 < plan.steps().size(); ++k)
    EXPECT_NEAR(plan.steps()[k].foothold.position.x(), mid.x() + (k + 1) * 0.5, 1e-12) << k;
  GaitParameters g;
  g.turn_deg = 60.0;
  EXPECT_THROW(g.validate(), ConfigError);
  set_parameter(g, "turn_deg", "-20");
  EXPECT_EQ(g.turn_deg, -20.0);
}

}  // namespace
}  // namespace hallux::planner
