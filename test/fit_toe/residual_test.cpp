// The residual and the robot's stance extraction on hand-made inputs (no
// simulation): what a walking and a fallen candidate cost, and how the
// robot's stances are cut from per-tick records.
#include <gtest/gtest.h>

#include <cmath>

#include "fit/residual.hpp"
#include "fit/robot_profile.hpp"
#include "grf/reference.hpp"

namespace hallux::fit_toe {
namespace {

Simulation walked_with(const grf::Profile& p) {
  Simulation s;
  s.walked = true;
  s.profile = p;
  s.stop_time = 4.0;
  s.end_time = 4.0;
  return s;
}

Simulation fell_at(double t) {
  Simulation s;
  s.walked = false;
  s.stop_time = 4.0;
  s.end_time = t;
  return s;
}

TEST(FitResidual, ZeroForTheReferenceItselfAndWeightedMeanSquareOtherwise) {
  const grf::Profile human = grf::reference_normal_walking(101);
  EXPECT_EQ(residuals(walked_with(human), human, {}).norm(), 0.0);
  grf::Profile shifted = human;
  for (double& v : shifted.vertical_mean) v += 0.1;  // 0.1 BW everywhere
  for (double& v : shifted.fore_aft_mean) v -= 0.2;
  ResidualOptions o;
  o.w_vertical = 2.0;
  o.w_fore_aft = 0.5;
  const Eigen::VectorXd r = residuals(walked_with(shifted), human, o);
  ASSERT_EQ(r.size(), 202);
  // 0.5 (w_v^2 0.1^2 + w_x^2 0.2^2): half the weighted mean squares.
  EXPECT_NEAR(cost_of(r), 0.5 * (4 * 0.01 + 0.25 * 0.04), 1e-12);
}

TEST(FitResidual, FallIsAboveAnyWalkingProfileAndContinuousInFallTime) {
  const grf::Profile human = grf::reference_normal_walking(101);
  grf::Profile flat_zero = human;  // a robot that does nothing right: 0 force all stance
  for (double& v : flat_zero.vertical_mean) v = 0;
  for (double& v : flat_zero.fore_aft_mean) v = 0;
  const double worst_walk = cost_of(residuals(walked_with(flat_zero), human, {}));
  const double late = cost_of(residuals(fell_at(3.99), human, {}));
  const double early = cost_of(residuals(fell_at(1.0), human, {}));
  EXPECT_GT(late, 3 * worst_walk);
  EXPECT_GT(early, late);  // falling sooner is worse: a slope towards walking
  EXPECT_NEAR(cost_of(residuals(fell_at(3.0), human, {})), cost_of(residuals(fell_at(3.0 + 1e-6), human, {})), 1e-5);
  EXPECT_TRUE(std::isfinite(early));
}

TEST(FitResidual, GridMismatchIsAnErrorNamingSamples) {
  const grf::Profile human = grf::reference_normal_walking(101);
  try {
    residuals(walked_with(grf::reference_normal_walking(51)), human, {});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--samples"), std::string::npos) << e.what();
  }
}

// Left foot: standing until 1 s, a stance 2.0-3.0 s with a 40 ms bounce after
// touchdown, and contact again from 3.8 s to the end (cut off).
std::vector<walk::TickRecord> records(double bw) {
  std::vector<walk::TickRecord> rec;
  for (int k = 0; k <= 4000; ++k) {
    walk::TickRecord r;
    r.tick = k;
    r.t = k * 1e-3;
    double fz = 0, fx = 0;
    if (r.t < 1.0) fz = 0.5 * bw;
    if (r.t >= 2.0 && r.t <= 3.0 && !(r.t > 2.05 && r.t < 2.09)) {
      const double s = (r.t - 2.0) / 1.0;
      fz = bw * std::sin(M_PI * s);
      fx = 0.2 * bw * std::sin(2 * M_PI * s) * -1.0;
    }
    if (r.t >= 3.8) fz = 0.5 * bw;
    r.foot[0] << 0.7 * fx, 0, 0.7 * fz, 0, 0, 0;  // split over sole and toe link
    r.toe[0] << 0.3 * fx, 0, 0.3 * fz, 0, 0, 0;
    rec.push_back(r);
  }
  return rec;
}

TEST(FitRobotStances, BounceIsPartOfTheStanceAndCutRunsAreLeftOut) {
  const double bw = 1450.0;
  RobotStanceOptions o;
  o.lowpass_hz = 0;  // compare to the exact signal
  const std::vector<grf::Stance> s = robot_stances(records(bw), 0, bw, o);
  ASSERT_EQ(s.size(), 1u);  // standing at the start and the run at the end touch the records' ends
  const double ramp = std::asin(o.threshold_n / bw) / M_PI;  // s from 2.0 to the 20 N crossing
  EXPECT_NEAR(s[0].t_on, 2.0 + ramp, 1e-4);
  EXPECT_NEAR(s[0].t_off, 3.0 - ramp, 1e-4);
  ASSERT_EQ(s[0].vertical.size(), 101u);
  EXPECT_NEAR(s[0].vertical[50], 1.0, 0.01);   // whole foot (sole + toe), in BW
  EXPECT_NEAR(s[0].fore_aft[75], 0.2, 0.01);   // propulsive late
  EXPECT_NEAR(s[0].fore_aft[25], -0.2, 0.01);  // braking early

  o.max_gap_s = 0.01;  // the bounce now splits the stance: only the longer part stays
  const std::vector<grf::Stance> split = robot_stances(records(bw), 0, bw, o);
  ASSERT_EQ(split.size(), 1u);
  EXPECT_NEAR(split[0].t_on, 2.09, 2e-3);

  o.max_gap_s = 0.1;
  o.t_from = 2.5;  // outside the window: nothing
  EXPECT_TRUE(robot_stances(records(bw), 0, bw, o).empty());
}

}  // namespace
}  // namespace hallux::fit_toe
