// Overlay maths: CoP from a world-origin wrench, measured ICP, plan fields.
#include <gtest/gtest.h>

#include <cmath>

#include "hallux/render/overlays.hpp"

using namespace hallux::render;

TEST(Overlays, CentreOfPressureFromWorldOriginMoment) {
  // 700 N straight up at (0.3, -0.1): m = p x f = (p_y f_z, -p_x f_z, 0).
  const double fz = 700.0, px = 0.3, py = -0.1;
  const double w[6] = {0, 0, fz, py * fz, -px * fz, 0};
  const auto cop = centre_of_pressure(w);
  ASSERT_TRUE(cop);
  EXPECT_NEAR(cop->x(), px, 1e-12);
  EXPECT_NEAR(cop->y(), py, 1e-12);
  const double lifted[6] = {0, 0, 2.0, 0, 0, 0};  // below the 10 N contact threshold
  EXPECT_FALSE(centre_of_pressure(lifted));
  const double nan[6] = {0, 0, NAN, 0, 0, 0};
  EXPECT_FALSE(centre_of_pressure(nan));
}

TEST(Overlays, MeasuredIcpUsesOmegaFromComHeight) {
  hallux::robot_state_t s{};
  s.com[0] = 0.1;
  s.com[1] = 0.02;
  s.com[2] = 0.9;
  s.com_velocity[0] = 0.5;
  s.com_velocity[1] = -0.1;
  const double omega = std::sqrt(9.81 / 0.9);
  const auto icp = measured_icp(s);
  ASSERT_TRUE(icp);
  EXPECT_NEAR(icp->x(), 0.1 + 0.5 / omega, 1e-12);
  EXPECT_NEAR(icp->y(), 0.02 - 0.1 / omega, 1e-12);
  s.com[2] = 0.0;
  EXPECT_FALSE(measured_icp(s));
}

TEST(Overlays, NetCopAveragesFeetAndToesByForce) {
  hallux::robot_state_t s{};
  auto push = [](double* w, double fz, double x, double y) {
    w[2] = fz;
    w[3] = y * fz;
    w[4] = -x * fz;
  };
  push(s.foot_wrench[0], 300, 0.0, 0.1);
  push(s.toe_wrench[0], 100, 0.2, 0.1);
  push(s.foot_wrench[1], 400, 0.1, -0.1);
  const auto cop = measured_cop(s);
  ASSERT_TRUE(cop);
  EXPECT_NEAR(cop->x(), (100 * 0.2 + 400 * 0.1) / 800.0, 1e-12);
  EXPECT_NEAR(cop->y(), (300 * 0.1 + 100 * 0.1 - 400 * 0.1) / 800.0, 1e-12);
  const OverlayData d = make_overlays(&s, nullptr, nullptr);
  EXPECT_EQ(d.grf.size(), 3u);  // both feet and the left toe
  int toes = 0;
  for (const auto& a : d.grf) toes += a.toe;
  EXPECT_EQ(toes, 1);
}

TEST(Overlays, FootstepsFromPlanElseFootstepPlan) {
  hallux::footstep_plan_t fp{};
  fp.num_steps = 2;
  fp.steps.resize(2);
  hallux::walking_plan_t wp{};
  wp.icp_des[0] = 0.4;
  wp.cmp_des[1] = -0.05;
  OverlayData d = make_overlays(nullptr, &wp, &fp);
  EXPECT_EQ(d.footsteps.size(), 2u);  // plan preview empty: the footstep plan's
  ASSERT_TRUE(d.icp_des);
  EXPECT_DOUBLE_EQ(d.icp_des->x(), 0.4);
  EXPECT_DOUBLE_EQ(d.cmp_des->y(), -0.05);
  EXPECT_FALSE(d.icp);
  wp.num_footsteps = 1;
  wp.footsteps.resize(1);
  d = make_overlays(nullptr, &wp, &fp);
  EXPECT_EQ(d.footsteps.size(), 1u);
}

TEST(Overlays, CentreOfPressureOnTheTerrainUnderIt) {
  // A slanted force at a point on a 0.15 m block: m = p x f about the origin.
  const Eigen::Vector3d p(0.3, -0.1, 0.15), f(50.0, -20.0, 700.0);
  const Eigen::Vector3d m = p.cross(f);
  const double w[6] = {f.x(), f.y(), f.z(), m.x(), m.y(), m.z()};
  const auto on_block = centre_of_pressure(w, 10.0, 0.15);
  ASSERT_TRUE(on_block);
  EXPECT_NEAR(on_block->x(), 0.3, 1e-12);
  EXPECT_NEAR(on_block->y(), -0.1, 1e-12);
  // The overlays put the arrow there, on the block's top.
  hallux::robot_state_t s{};
  for (int k = 0; k < 6; ++k) s.foot_wrench[0][k] = w[k];
  const hallux::terrain::Terrain block({{0.0, 1.0, -1.0, 1.0, 0.15}}, "block");
  const OverlayData d = make_overlays(&s, nullptr, nullptr, block);
  ASSERT_EQ(d.grf.size(), 1u);
  EXPECT_LT((d.grf[0].origin - p).norm(), 1e-12);
}
