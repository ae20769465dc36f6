// Push recovery without stepping, in one process over memq:// (the push is
// Plant::push on the pelvis for 0.1 s at t = 1 s).  Largest impulses that
// the bench survived (hallux-bench-controller --push-force, 4 s runs):
//   flat: sagittal 50 N s (falls at 60), lateral 60 N s (falls at 70)
//   toe:  lateral 60 N s (falls at 70); backwards 60 N s and more; forwards
//         13 N s (falls at 14.5).  Forwards is short because the CMP may only
//         go to the toe hinge (toe points count there: loading the toe tips
//         bent the toes up and the feet slid), and the standing CoM sits
//         3.3 cm behind the hinge.  With the CoM over that polygon's middle
//         the bench survived 40 N s, but then the start pose is not held.
// The tests push at about 60-65 % of those.
#include <gtest/gtest.h>

#include "closed_loop_support.hpp"

namespace hallux {
namespace {

// min_icp_error: the push must at least move the ICP this far (a small push
// moves it little: 8 N s on 148 kg is 0.054 m/s, 1.8 cm of ICP at omega 3).
void expect_recovers(const std::string& model, const Eigen::Vector3d& force, double min_icp_error = 0.02) {
  test::PushSpec push;
  push.time = 1.0;
  push.force = force;
  push.duration = 0.1;
  const test::RunResult r = test::run_closed_loop(model, 4.0, push);
  EXPECT_EQ(r.end, walk::WalkEnd::Completed) << "fell";
  EXPECT_EQ(r.fallbacks, 0);
  EXPECT_GT(r.min_pelvis_height, 0.80);
  EXPECT_LT(r.max_slip, 0.03);
  EXPECT_GT(r.max_icp_error, min_icp_error) << "the push did not move the ICP";
  EXPECT_LT(r.final_icp_error, 0.02) << "ICP not back over the feet 3 s after the push";
  EXPECT_LT(r.max_equality_residual, 1e-6);
  std::printf("[ measured ] %s push %.0f N s: max ICP error %.3f m, final %.4f m, slip %.4f m, min pelvis %.3f m\n",
              model.c_str(), force.norm() * push.duration, r.max_icp_error, r.final_icp_error, r.max_slip,
              r.min_pelvis_height);
}

TEST(Push, FlatSagittal30Ns) { expect_recovers("flat", Eigen::Vector3d(300, 0, 0)); }
TEST(Push, FlatLateral40Ns) { expect_recovers("flat", Eigen::Vector3d(0, 400, 0)); }
TEST(Push, ToeLateral40Ns) { expect_recovers("toe", Eigen::Vector3d(0, 400, 0)); }
TEST(Push, ToeForward8Ns) { expect_recovers("toe", Eigen::Vector3d(80, 0, 0), 0.01); }
TEST(Push, ToeBackward35Ns) { expect_recovers("toe", Eigen::Vector3d(-350, 0, 0)); }

}  // namespace
}  // namespace hallux
