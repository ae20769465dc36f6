// The built-in reference has its extremes exactly at the documented knots
// (docs/human-grf.md, typical walking at 1.0-1.5 m/s) and is a smooth, overshoot-free curve.
#include <gtest/gtest.h>

#include <cmath>

#include "grf/characteristics.hpp"
#include "grf/reference.hpp"

namespace hallux::grf {
namespace {

TEST(GrfReference, PeaksWhereDocumented) {
  const Profile p = reference_normal_walking(101);
  ASSERT_EQ(p.percent.size(), 101u);
  const auto c = characteristics(p.percent, p.vertical_mean, p.fore_aft_mean);
  EXPECT_NEAR(c.f1.value, 1.10, 1e-9);
  EXPECT_DOUBLE_EQ(c.f1.percent, 25.0);
  EXPECT_NEAR(c.valley.value, 0.75, 1e-9);
  EXPECT_DOUBLE_EQ(c.valley.percent, 48.0);
  EXPECT_NEAR(c.f2.value, 1.17, 1e-9);
  EXPECT_DOUBLE_EQ(c.f2.percent, 78.0);
  EXPECT_NEAR(c.braking.value, -0.18, 1e-9);
  EXPECT_DOUBLE_EQ(c.braking.percent, 18.0);
  EXPECT_NEAR(c.propulsive.value, 0.20, 1e-9);
  EXPECT_DOUBLE_EQ(c.propulsive.percent, 87.0);
  EXPECT_NEAR(c.crossover_percent, 56.0, 1e-6);
  EXPECT_NEAR(p.vertical_mean.front(), 0.0, 1e-12);
  EXPECT_NEAR(p.vertical_mean.back(), 0.0, 1e-12);
}

TEST(GrfReference, NoOvershootOnAFineGrid) {
  // On 10001 points nothing may exceed the knots: extremes are the knots.
  const Profile p = reference_normal_walking(10001);
  double vmax = 0, fmin = 0, fmax = 0;
  for (std::size_t i = 0; i < p.percent.size(); ++i) {
    vmax = std::max(vmax, p.vertical_mean[i]);
    fmin = std::min(fmin, p.fore_aft_mean[i]);
    fmax = std::max(fmax, p.fore_aft_mean[i]);
    EXPECT_GE(p.vertical_mean[i], -1e-12);
  }
  EXPECT_NEAR(vmax, 1.17, 1e-9);
  EXPECT_NEAR(fmin, -0.18, 1e-9);
  EXPECT_NEAR(fmax, 0.20, 1e-9);
}

TEST(GrfReference, ContinuousAndSmooth) {
  // C1: no jumps between neighbouring samples on a fine grid.
  const Profile p = reference_normal_walking(2001);
  for (std::size_t i = 1; i < p.percent.size(); ++i) {
    EXPECT_LT(std::fabs(p.vertical_mean[i] - p.vertical_mean[i - 1]), 0.01);
    EXPECT_LT(std::fabs(p.fore_aft_mean[i] - p.fore_aft_mean[i - 1]), 0.01);
  }
}

}  // namespace
}  // namespace hallux::grf
