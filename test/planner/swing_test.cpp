// Swing-foot trajectory: reaches the apex height, lands flat with zero
// velocity and acceleration (or, with a landing approach, straight down at
// the set speed), derivatives consistent.
#include <gtest/gtest.h>

#include "hallux/planner/swing_trajectory.hpp"
#include "planner_test_support.hpp"

namespace hallux::planner {
namespace {

TEST(Swing, ApexHeightAndStillAtBothEnds) {
  Foothold a, b;
  a.position = {0.0, 0.1, 0.0};
  b.position = {1.0, 0.1, 0.0};
  b.yaw = 0.2;
  const SwingTrajectory sw(a, b, 0.15, 0.7);
  double z_max = 0.0;
  for (int i = 0; i <= 7000; ++i) z_max = std::max(z_max, sw.at(0.7 * i / 7000).position.z());
  EXPECT_NEAR(z_max, 0.15, 1e-9);
  EXPECT_NEAR(sw.at(0.35).position.z(), 0.15, 1e-12);
  for (double t : {0.0, 0.7}) {
    const SwingSample s = sw.at(t);
    EXPECT_LT(s.velocity.norm(), 1e-12) << t;
    EXPECT_LT(s.acceleration.norm(), 1e-9) << t;
    EXPECT_NEAR(s.yaw_rate, 0.0, 1e-12);
  }
  const SwingSample end = sw.at(0.7);
  EXPECT_LT((end.position - b.position).norm(), 1e-12);
  EXPECT_NEAR(end.orientation.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()))),
              0.0, 1e-12);
}

TEST(Swing, VelocityAndAccelerationAreTheDerivatives) {
  Foothold a, b;
  a.position = {0.2, -0.1, 0.0};
  b.position = {1.2, -0.05, 0.03};
  const SwingTrajectory sw(a, b, 0.12, 0.7);
  const double h = 1e-5;
  for (double t = 0.01; t < 0.69; t += 0.013) {
    const Eigen::Vector3d v = (sw.at(t + h).position - sw.at(t - h).position) / (2 * h);
    const Eigen::Vector3d acc = (sw.at(t + h).velocity - sw.at(t - h).velocity) / (2 * h);
    EXPECT_LT((v - sw.at(t).velocity).norm(), 1e-6);
    EXPECT_LT((acc - sw.at(t).acceleration).norm(), 1e-4);
  }
  // Apex above the straight line at mid-swing.
  EXPECT_NEAR(sw.at(0.35).position.z(), 0.015 + 0.12, 1e-12);
}

TEST(Swing, PlanSwingsFromLiftOffToFoothold) {
  const WalkingPlan plan = test::default_plan("toe");
  for (const Phase& ph : plan.phases()) {
    if (ph.type != PhaseType::Swing) continue;
    const Footstep& step = plan.steps()[ph.step];
    const int side = step.foothold.side;
    const PlanSample start = plan.sample(ph.t0), mid = plan.sample(0.5 * (ph.t0 + ph.t1)),
                     end = plan.sample(ph.t1 - 1e-9);
    EXPECT_EQ(start.swing_side, side);
    EXPECT_EQ(start.support, side == kLeft ? kRightSupport : kLeftSupport);
    EXPECT_LT((start.swing.position - plan.feet_before(ph.step)[side].position).norm(), 1e-9);
    // The default plan lands straight down at 0.1 m/s (touchdown_speed).
    EXPECT_GT(mid.swing.position.z() - step.foothold.position.z(), 0.13);
    EXPECT_LT((end.swing.position - step.foothold.position).norm(), 1e-6);
    EXPECT_LT((end.swing.velocity - Eigen::Vector3d(0, 0, -0.1)).norm(), 1e-6);
  }
}

TEST(Swing, LandingApproachEndsStraightDownAtItsSpeed) {
  Foothold a, b;
  a.position = {0.0, 0.1, 0.0};
  b.position = {1.0, 0.1, 0.02};
  const double T = 0.7, speed = 0.1, height = 0.01, t_approach = height / speed;
  const SwingTrajectory sw(a, b, 0.15, T, SwingLanding{speed, height});
  // The last 0.1 s: on the foothold's vertical, moving down at `speed`.
  for (double t = T - t_approach + 1e-6; t <= T; t += 0.01) {
    const SwingSample s = sw.at(t);
    EXPECT_LT((s.position.head<2>() - b.position.head<2>()).norm(), 1e-9) << t;
    EXPECT_NEAR(s.position.z(), b.position.z() + speed * (T - t), 1e-9) << t;
    EXPECT_LT((s.velocity - Eigen::Vector3d(0, 0, -speed)).norm(), 1e-9) << t;
  }
  // Continuous into the approach: the main part ends where it starts.
  const SwingSample before = sw.at(T - t_approach - 1e-7), after = sw.at(T - t_approach + 1e-7);
  EXPECT_LT((before.position - after.position).norm(), 1e-6);
  EXPECT_LT((before.velocity - after.velocity).norm(), 1e-5);
  EXPECT_LT(before.acceleration.norm(), 1e-3);
  // Never below the foothold, and still clear of the ground where the bump
  // alone (no approach) would be moving down fastest near it.
  double z_min = 1.0, z_max = 0.0;
  for (int i = 0; i <= 700; ++i) {
    const double z = sw.at(T * i / 700).position.z();
    if (T * i / 700 > 0.35) z_min = std::min(z_min, z);
    z_max = std::max(z_max, z);
  }
  EXPECT_GE(z_min, b.position.z() - 1e-12);
  EXPECT_GT(z_max, 0.15);
  EXPECT_LT(z_max, 0.2);
}

TEST(Swing, LandingApproachDerivativesAreConsistent) {
  Foothold a, b;
  a.position = {0.2, -0.1, 0.0};
  b.position = {1.2, -0.05, 0.03};
  const SwingTrajectory sw(a, b, 0.12, 0.7, SwingLanding{0.1, 0.01});
  const double h = 1e-5;
  for (double t = 0.01; t < 0.69; t += 0.013) {
    const Eigen::Vector3d v = (sw.at(t + h).position - sw.at(t - h).position) / (2 * h);
    const Eigen::Vector3d acc = (sw.at(t + h).velocity - sw.at(t - h).velocity) / (2 * h);
    EXPECT_LT((v - sw.at(t).velocity).norm(), 1e-6) << t;
    EXPECT_LT((acc - sw.at(t).acceleration).norm(), 1e-3) << t;
  }
}

}  // namespace
}  // namespace hallux::planner
