// The whole-body controller holds Atlas standing, in one process over memq://
// with the plant's own LCM loop (flat and toe models).
#include <gtest/gtest.h>

#include "closed_loop_support.hpp"

namespace hallux {
namespace {

class Standing : public ::testing::TestWithParam<std::string> {};

// 10 s of quiet standing: every tick solved by the QP, the dynamics equality
// met, the pelvis steady and the feet where they started.
TEST_P(Standing, TenSecondsWithoutDriftOrSlip) {
  const test::RunResult r = test::run_closed_loop(GetParam(), 10.0);
  EXPECT_EQ(r.end, walk::WalkEnd::Completed);
  EXPECT_EQ(r.ticks, 10000);
  EXPECT_EQ(r.fallbacks, 0);
  EXPECT_LT(r.pelvis_drift, 0.02);
  EXPECT_LT(r.max_slip, 0.005);
  // The QP's floating-base (and toe) rows of the equations of motion hold,
  // and inverse dynamics leaves no residual on the unactuated base.
  EXPECT_LT(r.max_equality_residual, 1e-6);
  EXPECT_LT(r.max_id_base_residual, 1e-6);
  EXPECT_LT(r.final_icp_error, 0.01);
  // Commanded leg accelerations are what the plant does (RMS over leg joints
  // and ticks after 1 s).
  EXPECT_LT(r.accel_rms, ACCEL_TOLERANCE);
  std::printf(
      "[ measured ] drift %.2e m, slip %.2e m, eq residual %.1e, ID base residual %.1e, ICP error %.1e m, "
      "accel RMS error %.3f rad/s^2 (realised RMS %.3f)\n",
      r.pelvis_drift, r.max_slip, r.max_equality_residual, r.max_id_base_residual, r.final_icp_error, r.accel_rms,
      r.accel_signal_rms);
}

INSTANTIATE_TEST_SUITE_P(Models, Standing, ::testing::Values("flat", "toe"));

}  // namespace
}  // namespace hallux
