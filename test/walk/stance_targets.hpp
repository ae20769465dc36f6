#pragma once
// The paper's walk logged and read as a gait lab reads it, and the human
// stance targets every clean stance is held to (docs/RESULTS.md): the set-up
// and the checks the stance tests share.
#include <gtest/gtest.h>

#include <string>

#include "hallux/walk/walk_runner.hpp"
#include "hallux/walk_report/model_run.hpp"
#include "walk_test_support.hpp"

namespace hallux::test {

// Runs `o` with a log in a scratch directory `name` and returns the walk
// report's stance numbers; a walk that did not complete fails the test.
inline walk_report::StanceSummary logged_walk_stance(const std::string& name, walk::WalkOptions o) {
  const fs::path dir = scratch_dir(name);
  o.record_ticks = false;
  o.log_path = (dir / "walk.lcmlog").string();
  const walk::WalkResult r = walk::run_walk(o);
  EXPECT_STREQ(walk::to_string(r.end), "completed") << name << ": " << r.message;
  const walk_report::ModelRun run =
      walk_report::analyse_log(o.model, o.log_path, walk_report::MetricOptions{}, "--" + o.model);
  fs::remove_all(dir);
  return run.metrics.stance;
}

// Every clean stance leaves the ground unloaded, has its second hump, brakes
// early and propels late as people do; no raw peak above 1.5 BW after the
// start, the mean stance within 0.15 BW RMS of people's.
inline void expect_stance_targets(const walk_report::StanceSummary& s, const std::string& label) {
  ASSERT_GE(s.stances.size(), 4u) << label << ": clean stances of both feet";
  for (const walk_report::StanceMetrics& st : s.stances) {
    const std::string which = label + (st.side == 0 ? " left" : " right") + " stance at " + std::to_string(st.t_on);
    // People leave the ground unloaded; the trailing foot used to leave with 0.15-0.26 BW.
    EXPECT_LE(st.liftoff_load_bw, 0.05) << which;
    EXPECT_GE(st.points.f2.value, 1.0) << which;
    EXPECT_LT(st.points.braking.value, -0.08) << which;
    EXPECT_LT(st.points.braking.percent, 30.0) << which;
    // People push off with 0.10-0.20 BW; the flat foot used to with 0.05-0.09.
    EXPECT_GE(st.points.propulsive.value, 0.10) << which;
    EXPECT_GT(st.points.propulsive.percent, 50.0) << which;
  }
  EXPECT_LE(s.max_raw_bw, 1.5) << label << ": largest raw vertical force, BW";
  EXPECT_LE(s.rms_vertical_bw, 0.15) << label << ": mean stance's RMS from the human mean, BW";
}

}  // namespace hallux::test
