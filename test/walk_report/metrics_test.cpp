// The table's numbers on synthetic walks, against values worked out from
// the known signals (synthetic_walk.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "hallux/walk_report/walk_metrics.hpp"
#include "test_support.hpp"

using namespace hallux::walk_report;
using namespace hallux::walk_report::test;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLastT = kDuration - 1e-3;  // last tick's time

// Mean of 1 + 0.02 sin(2 pi t) over [a, b].
double com_z_mean(double a, double b) {
  return 1.0 + 0.02 * (std::cos(2 * kPi * a) - std::cos(2 * kPi * b)) / (2 * kPi * (b - a));
}

}  // namespace

TEST(WalkMetrics, CompletedWalk) {
  const ModelRun run = analyse_synthetic("completed", SyntheticWalk{});
  const WalkMetrics& m = run.metrics;
  EXPECT_EQ(m.outcome.kind, Outcome::Completed);
  EXPECT_EQ(m.analysed_end, run.series.samples.size());
  EXPECT_NEAR(m.distance, com_x(kLastT), 1e-9);

  // Walking window = first swing start .. last touchdown.
  EXPECT_NEAR(m.t_window_begin, kSwing1, 1.5e-3);
  EXPECT_NEAR(m.t_window_end, kLand3, 1.5e-3);
  EXPECT_NEAR(m.com_z_mean, com_z_mean(kSwing1, kLand3), 5e-5);  // discrete mean vs integral
  EXPECT_NEAR(m.com_z_min, 0.98, 1e-6);                          // sin = -1 at t = 0.75, 1.75, 2.75 (sampled)
  EXPECT_NEAR(m.com_z_max, 1.02, 1e-6);
  EXPECT_NEAR(m.com_z_range, 0.04, 2e-6);
}

TEST(WalkMetrics, SecondKneePeakPerLeftStep) {
  const ModelRun run = analyse_synthetic("knee_peaks", SyntheticWalk{});
  const WalkMetrics& m = run.metrics;
  ASSERT_EQ(m.knee_peaks.size(), 2u);
  // Heel strike at 1.2 s, double support until the right toe-off at 1.45 s:
  // the knee sine 0.5 + 0.3 sin(2 pi t) peaks inside at 1.25 s.
  EXPECT_NEAR(m.knee_peaks[0].t_strike, kLand1, 1.5e-3);
  EXPECT_NEAR(m.knee_peaks[0].t, 1.25, 1e-3);
  EXPECT_NEAR(m.knee_peaks[0].angle, 0.8, 1e-6);
  EXPECT_TRUE(m.knee_peaks[0].closed);
  // Last heel strike at 3.1 s, no right toe-off after it: up to the log end;
  // amplitude 0.1 after 2.5 s, peak at 3.25 s.
  EXPECT_NEAR(m.knee_peaks[1].t, 3.25, 1e-3);
  EXPECT_NEAR(m.knee_peaks[1].angle, 0.6, 1e-6);
  EXPECT_FALSE(m.knee_peaks[1].closed);
  EXPECT_NEAR(m.knee_peak_mean, 0.7, 1e-6);
  EXPECT_NEAR(m.knee_peak_max, 0.8, 1e-6);
}

TEST(WalkMetrics, ToeOffGrfPeakIsOverTheLastThirtyPercentOfTheStance) {
  for (bool toes : {true, false}) {
    SyntheticWalk walk;
    walk.toes = toes;
    const ModelRun run = analyse_synthetic(toes ? "grf_toe" : "grf_flat", walk);
    const WalkMetrics& m = run.metrics;
    ASSERT_EQ(m.toe_off.size(), 1u) << toes;
    // Stance 1.2 .. 2.396 s, forces low-passed at 20 Hz before the peaks are
    // taken.  x rises as 100 (t - 1.2) to ~120 N at lift-off; the 300 N
    // spike at 1.3 s is early in the stance (and filtered away).  z: the
    // 1500 N hump at 1.5 s is outside the last 30 %, the 1200 N one at 2.2 s
    // inside.  With toes the force is split between sole and toe link, and
    // at heel rise all on the toe link: the sum counts.  The filter rounds
    // the ramp's end and the hump's tip by a few per cent.
    const double ramp_end = 100.0 * (kSwing3 - 0.005 - kLand1);
    EXPECT_NEAR(m.toe_off[0].fx, ramp_end, 0.03 * ramp_end) << toes;
    EXPECT_NEAR(m.toe_off_fx_max, ramp_end, 0.03 * ramp_end) << toes;
    EXPECT_NEAR(m.toe_off_fz_max, 1200.0, 0.02 * 1200.0) << toes;
    EXPECT_LT(m.toe_off_fz_max, 1300.0) << toes << ": the early hump must not count";
  }
}

TEST(WalkMetrics, PositiveWorkAndEnergyPerMetre) {
  const ModelRun run = analyse_synthetic("work", SyntheticWalk{});
  const WalkMetrics& m = run.metrics;
  // 60 sin^2 on one hip and the positive lobes of -20 cos on the other;
  // the negative back power and the toe springs' power do not count.
  const double want = positive_work(kLastT);
  ASSERT_GT(want, 140.0);
  EXPECT_NEAR(m.positive_work, want, 0.01);  // trapezoid rule at 1 ms
  EXPECT_NEAR(m.energy_per_metre, want / com_x(kLastT), 0.01);
  EXPECT_EQ(run.series.actuated_joints.size(), 5u);
  EXPECT_TRUE(run.series.actuated_from_command);
}

TEST(WalkMetrics, AFallIsReportedAndNumbersStopAtTheUnfinishedStep) {
  SyntheticWalk walk;
  walk.fall_at = 2.0;  // in the right swing that starts at 1.45 s
  const ModelRun run = analyse_synthetic("fell", walk);
  const WalkMetrics& m = run.metrics;
  EXPECT_EQ(m.outcome.kind, Outcome::Fell);
  EXPECT_NE(m.outcome.text.find("fell at t=2.000 s"), std::string::npos) << m.outcome.text;
  // Analysed: up to the right swing's start, so the double support after
  // the left touchdown at 1.2 s is in, the swing the robot fell in is not.
  EXPECT_NEAR(m.t_analysed_end, kSwing2 - 1e-3, 1.5e-3);
  EXPECT_NEAR(m.distance, com_x(m.t_analysed_end), 1e-9);
  EXPECT_NEAR(m.t_window_end, kLand1, 1.5e-3);
  EXPECT_NEAR(m.com_z_mean, com_z_mean(kSwing1, kLand1), 5e-5);
  ASSERT_EQ(m.knee_peaks.size(), 1u);
  EXPECT_NEAR(m.knee_peaks[0].angle, 0.8, 1e-6);
  EXPECT_TRUE(m.toe_off.empty());  // the left stance from 1.2 s never ended
  EXPECT_NEAR(m.positive_work, positive_work(m.t_analysed_end), 0.01);
}

TEST(WalkMetrics, ALogWithoutThePlantsEndIsTruncated) {
  SyntheticWalk walk;
  walk.plant_end = false;
  const ModelRun run = analyse_synthetic("truncated", walk);
  EXPECT_EQ(run.metrics.outcome.kind, Outcome::Truncated);
  EXPECT_NE(run.metrics.outcome.text.find("without the plant's end"), std::string::npos);
}

TEST(WalkMetrics, ToeSpringFromTheLog) {
  // The synthetic left toe's torque is -300 theta; the right toe never moves.
  EXPECT_NEAR(analyse_synthetic("spring_toe", SyntheticWalk{}).metrics.toe_stiffness, 300.0, 1e-6);
  SyntheticWalk flat;
  flat.toes = false;
  EXPECT_TRUE(std::isnan(analyse_synthetic("spring_flat", flat).metrics.toe_stiffness));
}
