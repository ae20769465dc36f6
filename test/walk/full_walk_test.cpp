// The paper's experiment, in one process: both models walk the 5 steps of
// 0.5 m and the closing step without falling, and end within 5 cm of the
// planned final footholds with the feet together.
#include <gtest/gtest.h>

#include <string>

#include "hallux/walk/walk_runner.hpp"
#include "walk_test_support.hpp"

namespace hallux {
namespace {

constexpr double kFinalTolerance = 0.05;  // m

// Lift-offs seen in the records: a foot with neither its sole nor its toe
// link in contact for more than 0.1 s after having stood.
int swings(const std::vector<walk::TickRecord>& records, int side) {
  int count = 0, airborne_ticks = 0;
  for (const walk::TickRecord& r : records) {
    const bool down = r.foot_contact[side] || r.toe_contact[side];
    airborne_ticks = down ? 0 : airborne_ticks + 1;
    if (airborne_ticks == 100) ++count;
  }
  return count;
}

class FullWalk : public ::testing::TestWithParam<std::string> {};

TEST_P(FullWalk, CompletesThePaperWalkAndEndsWithTheFeetTogetherWherePlanned) {
  walk::WalkOptions o;
  o.model = GetParam();
  const walk::WalkResult r = walk::run_walk(o);
  ASSERT_STREQ(walk::to_string(r.end), "completed") << o.model << ": " << r.message;
  EXPECT_GE(r.end_time, r.plan_end_time + 1.0) << "ran past the plan's end";
  EXPECT_EQ(r.planned_steps, 6) << "5 steps and the closing step";
  // 3 left steps (1, 3, 5) and 3 right ones (2, 4, closing).
  EXPECT_EQ(swings(r.records, 0), 3) << o.model;
  EXPECT_EQ(swings(r.records, 1), 3) << o.model;
  EXPECT_LT(r.final_position_error(), kFinalTolerance) << o.model << ": " << r.message;
  for (int side = 0; side < 2; ++side)
    EXPECT_LT(r.foot_error(side), kFinalTolerance) << o.model << " side " << side << ": " << r.message;
  // Feet together: side by side (the closing step), at the planned width.
  EXPECT_LT(std::abs(r.feet[0].position.x() - r.feet[1].position.x()), kFinalTolerance) << o.model;
  const double width = (r.planned_final[0].xy() - r.planned_final[1].xy()).norm();
  EXPECT_NEAR((r.feet[0].xy() - r.feet[1].xy()).norm(), width, kFinalTolerance) << o.model;
  EXPECT_GT(r.base.translation().z(), 0.7) << o.model << ": standing at the end";
}

// The whole walk as three processes (tools/hallux) ends in the state the
// in-process runner ends in, to the last bit.
TEST_P(FullWalk, ThreeProcessesEndInTheSameStateAsOneProcess) {
  const test::fs::path dir = test::scratch_dir("full-" + GetParam());
  walk::WalkOptions o;
  o.model = GetParam();
  o.record_ticks = false;
  o.final_state_path = (dir / "in-process.txt").string();
  const walk::WalkResult r = walk::run_walk(o);
  ASSERT_STREQ(walk::to_string(r.end), "completed") << o.model << ": " << r.message;
  const auto [rc, out] = test::run_command(
      test::launcher(o.model, r.duration, dir, "--fall-height 0.5 --final-state " + (dir / "processes.txt").string()));
  ASSERT_EQ(rc, 0) << out;
  EXPECT_EQ(test::read_text(dir / "in-process.txt"), test::read_text(dir / "processes.txt"));
  test::fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Models, FullWalk, ::testing::Values("toe", "flat"));

}  // namespace
}  // namespace hallux
