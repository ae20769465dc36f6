// The three processes also run against the wall clock (--mode realtime): the
// plant holds the newest command, the run ends when the plant's clock says
// so, and everyone stops.  Nothing here depends on how fast the machine is
// beyond standing with commands up to a few ticks old.
#include <gtest/gtest.h>

#include "walk_test_support.hpp"

namespace hallux {
namespace {

TEST(WalkRealtime, ThreeProcessesRunAgainstTheWallClockAndEnd) {
  const test::fs::path dir = test::scratch_dir("realtime");
  const auto [rc, out] = test::run_command(test::launcher(
      "flat", 2.0, dir, "--fall-height 0.5", "--mode realtime --planner-args '--start-delay 10'"));
  EXPECT_EQ(rc, 0) << out;
  const std::string end = test::plant_end_message((dir / "run.lcmlog").string());
  EXPECT_EQ(end.rfind("finished at t=2.000 s", 0), 0u) << end << "\n" << out;
  EXPECT_NE(out.find("hallux-controller: "), std::string::npos) << "the controller ended and said so: " << out;
  test::fs::remove_all(dir);
}

}  // namespace
}  // namespace hallux
