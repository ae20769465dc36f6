// The three processes also run against the wall clock (--mode realtime): the
// plant holds the newest command, the run ends when the plant's clock says
// so, and everyone stops.  Whether the robot stands depends on how far
// behind a loaded machine leaves the controller (it fell once here under a
// load of 4 on 2 cores), so either ending is accepted, but it must be one of
// the two, said clearly, and never a hang.
#include <gtest/gtest.h>

#include "walk_test_support.hpp"

namespace hallux {
namespace {

TEST(WalkRealtime, ThreeProcessesRunAgainstTheWallClockAndEnd) {
  const test::fs::path dir = test::scratch_dir("realtime");
  const auto [rc, out] = test::run_command(
      test::launcher("flat", 2.0, dir, "--fall-height 0.5", "--mode realtime --planner-args '--start-delay 10'"));
  ASSERT_TRUE(rc == 0 || rc == 3) << "finished (0) or fell (3), got " << rc << ": " << out;
  if (rc == 3) {
    EXPECT_NE(out.find("hallux-plant: fell at t="), std::string::npos) << out;
    std::printf("note: the realtime run fell on this machine: %s\n", out.c_str());
  }
  EXPECT_NE(out.find("hallux-controller: "), std::string::npos) << "the controller ended and said so: " << out;
  EXPECT_NE(out.find("hallux-planner: "), std::string::npos) << "the planner ended and said so: " << out;
  const std::string end = test::plant_end_message((dir / "run.lcmlog").string());
  if (rc == 0 && !end.empty()) {  // the logger may miss the last datagram
    EXPECT_EQ(end.rfind("finished at t=2.000 s", 0), 0u) << end;
  }
  test::fs::remove_all(dir);
}

}  // namespace
}  // namespace hallux
