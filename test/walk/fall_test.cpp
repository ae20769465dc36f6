// A push no controller survives ends the run as a fall, with a clear line and
// exit code 3, in one process and across processes; never a hang.
#include <gtest/gtest.h>

#include "hallux/walk/walk_runner.hpp"
#include "walk_test_support.hpp"

namespace hallux {
namespace {

// 3000 N forward on the pelvis for 0.1 s (300 N s; the controller survives 50-60).
plant::ScheduledPush impossible_push() {
  plant::ScheduledPush p;
  p.time = 0.5;
  p.force = Eigen::Vector3d(3000.0, 0.0, 0.0);
  p.duration = 0.1;
  return p;
}

TEST(WalkFall, ImpossiblePushInProcessEndsAsFell) {
  walk::WalkOptions o;
  o.model = "flat";
  o.duration = 5.0;
  o.pushes = {impossible_push()};
  const walk::WalkResult r = walk::run_walk(o);
  EXPECT_STREQ(walk::to_string(r.end), "fell") << r.message;
  EXPECT_EQ(walk::exit_code(r), 3);
  EXPECT_EQ(r.message.rfind("fell at t=", 0), 0u) << r.message;
  EXPECT_GT(r.end_time, 0.5);
  EXPECT_LT(r.end_time, 5.0) << "the fall must end the run";
}

TEST(WalkFall, ImpossiblePushAcrossProcessesExitsWith3AndSaysSo) {
  const test::fs::path dir = test::scratch_dir("fall");
  const auto [rc, out] =
      test::run_command(test::launcher("flat", 5.0, dir, "--fall-height 0.5 --push 0.5:3000,0,0:0.1"));
  EXPECT_EQ(rc, 3) << out;
  EXPECT_NE(out.find("hallux-plant: fell at t="), std::string::npos) << out;
  EXPECT_NE(out.find("hallux: the robot fell"), std::string::npos) << out;
  test::fs::remove_all(dir);
}

TEST(WalkFall, BadPushIsRefusedWithItsReason) {
  walk::WalkOptions o;
  plant::ScheduledPush p = impossible_push();
  p.body = "no_such_link";
  o.pushes = {p};
  try {
    walk::run_walk(o);
    FAIL() << "a push on an unknown body must be refused";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_link"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hallux
