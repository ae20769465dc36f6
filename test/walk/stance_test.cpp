// The paper's walk seen as a gait lab sees it (hallux-walk-report's stance
// numbers, every clean stance of both feet): the load is handed over in
// double support, so a foot leaves the ground unloaded; the vertical force
// has its second hump; the fore-aft force brakes early in stance and
// propels late, as people's does (docs/human-grf.md).
#include <gtest/gtest.h>

#include <string>

#include "hallux/walk/walk_runner.hpp"
#include "hallux/walk_report/model_run.hpp"
#include "walk_test_support.hpp"

namespace hallux {
namespace {

class Stance : public ::testing::TestWithParam<std::string> {};

TEST_P(Stance, LoadHandedOverBrakingThenPropulsion) {
  const test::fs::path dir = test::scratch_dir("stance-" + GetParam());
  walk::WalkOptions o;
  o.model = GetParam();
  o.record_ticks = false;
  o.log_path = (dir / "walk.lcmlog").string();
  const walk::WalkResult r = walk::run_walk(o);
  ASSERT_STREQ(walk::to_string(r.end), "completed") << o.model << ": " << r.message;
  const walk_report::ModelRun run =
      walk_report::analyse_log(o.model, o.log_path, walk_report::MetricOptions{}, "--" + o.model);
  const walk_report::StanceSummary& s = run.metrics.stance;
  ASSERT_GE(s.stances.size(), 4u) << "clean stances of both feet";
  for (const walk_report::StanceMetrics& st : s.stances) {
    const std::string which = o.model + (st.side == 0 ? " left" : " right") + " stance at " + std::to_string(st.t_on);
    // People leave the ground unloaded; the trailing foot used to leave with 0.15-0.26 BW.
    EXPECT_LE(st.liftoff_load_bw, 0.05) << which;
    EXPECT_GE(st.points.f2.value, 1.0) << which;
    EXPECT_LT(st.points.braking.value, -0.08) << which;
    EXPECT_LT(st.points.braking.percent, 30.0) << which;
    // People push off with 0.10-0.20 BW; the flat foot used to with 0.05-0.09.
    EXPECT_GE(st.points.propulsive.value, 0.10) << which;
    EXPECT_GT(st.points.propulsive.percent, 50.0) << which;
  }
  // Both models' stance is within the human targets (docs/RESULTS.md): no
  // raw peak above 1.5 BW anywhere after the start (the first steps from rest
  // included), the mean stance within 0.15 BW RMS of people's.
  EXPECT_LE(s.max_raw_bw, 1.5) << "largest raw vertical force, BW";
  EXPECT_LE(s.rms_vertical_bw, 0.15) << "mean stance's RMS from the human mean, BW";
  test::fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Models, Stance, ::testing::Values("toe", "flat"));

}  // namespace
}  // namespace hallux
