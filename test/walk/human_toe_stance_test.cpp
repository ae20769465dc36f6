// The toe model with a human-scaled toe spring (56 N m/rad, the top of the
// 22-56 N m/rad that people's MTP quasi-stiffness gives at Atlas' mass,
// docs/RESULTS.md) walks the paper's gait with the stance targets the
// default spring meets.  The toe-off bound's weight falls with the
// stiffness below toe_off.limit_reference_stiffness: at the full weight the
// bound's damping demand on the fast-bending soft toe took the load off the
// leading foot, and the plant's force reached 1.68 BW when it came back.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "hallux/walk/walk_runner.hpp"
#include "hallux/walk_report/model_run.hpp"
#include "walk_test_support.hpp"

namespace hallux {
namespace {

constexpr double kHumanScaledToe = 56.0;  // N m/rad

walk_report::StanceSummary paper_walk_stance(const std::string& name, const controller::ControllerParameters& p) {
  const test::fs::path dir = test::scratch_dir(name);
  walk::WalkOptions o;
  o.model = "toe";
  o.record_ticks = false;
  o.plant.toe_stiffness = kHumanScaledToe;
  o.controller = p;
  o.log_path = (dir / "walk.lcmlog").string();
  const walk::WalkResult r = walk::run_walk(o);
  EXPECT_STREQ(walk::to_string(r.end), "completed") << name << ": " << r.message;
  const walk_report::ModelRun run =
      walk_report::analyse_log(o.model, o.log_path, walk_report::MetricOptions{}, "--" + o.model);
  test::fs::remove_all(dir);
  return run.metrics.stance;
}

TEST(HumanScaledToe, PaperWalkMeetsTheStanceTargets) {
  const walk_report::StanceSummary s = paper_walk_stance("human-toe", controller::ControllerParameters{});
  ASSERT_GE(s.stances.size(), 4u) << "clean stances of both feet";
  for (const walk_report::StanceMetrics& st : s.stances) {
    const std::string which = std::string(st.side == 0 ? "left" : "right") + " stance at " + std::to_string(st.t_on);
    EXPECT_LE(st.liftoff_load_bw, 0.05) << which;
    EXPECT_GE(st.points.f2.value, 1.0) << which;
    EXPECT_LT(st.points.braking.value, -0.08) << which;
    EXPECT_GE(st.points.propulsive.value, 0.10) << which;
  }
  EXPECT_LE(s.max_raw_bw, 1.5) << "largest raw vertical force, BW";
  EXPECT_LE(s.rms_vertical_bw, 0.15) << "mean stance's RMS from the human mean, BW";
  std::printf("[ measured ] %g N m/rad: largest raw vertical force %.2f BW, RMS from people %.3f BW\n", kHumanScaledToe,
              s.max_raw_bw, s.rms_vertical_bw);
}

TEST(HumanScaledToe, TheFullBoundWeightSpikesTheLeadingFoot) {
  controller::ControllerParameters p;
  p.toe_off.limit_reference_stiffness = 0.0;  // the bound's weight as tuned at 300 N m/rad
  const walk_report::StanceSummary s = paper_walk_stance("human-toe-full-bound", p);
  EXPECT_GT(s.max_raw_bw, 1.6) << "largest raw vertical force with the bound at its full weight, BW";
  std::printf("[ measured ] the bound at its full weight: largest raw vertical force %.2f BW\n", s.max_raw_bw);
}

}  // namespace
}  // namespace hallux
