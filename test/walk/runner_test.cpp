// What the in-process runner hands back: per-tick records that agree with
// the log it writes, the plan's footholds, timing that adds up, the duration
// rule, and that two runs are identical.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>

#include "hallux/robot_state_t.hpp"
#include "hallux/walk/walk_runner.hpp"
#include "walk_test_support.hpp"

namespace hallux {
namespace {

walk::WalkOptions standing_start(const std::string& model, double seconds) {
  walk::WalkOptions o;
  o.model = model;
  o.duration = seconds;
  o.gait.start_delay = 10.0;  // stands for the whole run
  return o;
}

TEST(WalkRunner, RecordsEveryTickWithItsSupportAndTheWeightOnTheFeet) {
  const test::fs::path dir = test::scratch_dir("records");
  walk::WalkOptions o = standing_start("toe", 1.0);
  o.log_path = (dir / "walk.lcmlog").string();
  const walk::WalkResult r = walk::run_walk(o);
  ASSERT_STREQ(walk::to_string(r.end), "completed") << r.message;
  ASSERT_EQ(r.records.size(), 1000u);
  const double weight = 147.674 * 9.81;
  for (const walk::TickRecord& rec : r.records) {
    EXPECT_EQ(rec.support, 3) << "tick " << rec.tick << ": standing in the plan";
    if (rec.t < 0.2) continue;  // settling onto the contacts
    EXPECT_NEAR(rec.grf(0).z() + rec.grf(1).z(), weight, 0.05 * weight) << "tick " << rec.tick;
    EXPECT_TRUE(rec.foot_contact[0] && rec.foot_contact[1]) << "tick " << rec.tick;
  }
  // On the toe model part of each foot's load is on the toe link.
  EXPECT_GT(r.records.back().toe[0][2], 1.0);

  // The log holds the same ROBOT_STATEs, stamped with simulated time.
  lcm::LogFile log(o.log_path, "r");
  ASSERT_TRUE(log.good());
  size_t states = 0;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    if (e->channel != "ROBOT_STATE") continue;
    robot_state_t s;
    ASSERT_GT(s.decode(e->data, 0, e->datalen), 0);
    ASSERT_LT(static_cast<size_t>(s.tick), r.records.size());
    EXPECT_EQ(s.foot_wrench[0][2], r.records[s.tick].foot[0][2]);
    EXPECT_EQ(e->timestamp, s.utime);
    ++states;
  }
  EXPECT_EQ(states, 1000u);
  const auto [rc, out] = test::run_command(std::string(HALLUX_BINARY_DIR) + "/bin/hallux-log-summary " + o.log_path);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("1000 states"), std::string::npos) << out;
  test::fs::remove_all(dir);
}

TEST(WalkRunner, ReportsThePlansFootholdsAndWhereTheFeetAre) {
  const walk::WalkResult r = walk::run_walk(standing_start("flat", 0.3));
  ASSERT_STREQ(walk::to_string(r.end), "completed") << r.message;
  EXPECT_EQ(r.planned_steps, 6);
  // 5 steps of 0.5 m from feet side by side, then the closing step beside the last.
  for (int side = 0; side < 2; ++side) {
    EXPECT_NEAR(r.planned_final[side].position.x() - r.feet[side].position.x(), 2.5, 0.01) << side;
    EXPECT_NEAR(r.planned_final[side].position.y(), r.feet[side].position.y(), 0.01) << side;
    EXPECT_NEAR(r.foot_error(side), 2.5, 0.01);
  }
  EXPECT_NEAR(r.base.translation().z(), 0.88, 0.01);
  EXPECT_EQ(r.timing.ticks, 300);
  const walk::WalkTiming& t = r.timing;
  EXPECT_GT(t.plant, 0.0);
  EXPECT_GT(t.controller, 0.0);
  EXPECT_GT(t.planner, 0.0);
  EXPECT_NEAR(t.plant + t.planner + t.controller + t.recording + t.messaging, t.wall, 1e-6 + 1e-3 * t.wall);
}

// Observers see every tick once, in order, after the controller's answer and
// before the plant integrates it; and watching does not change the run.
TEST(WalkRunner, ObserversSeeEveryTickOnceAndChangeNothing) {
  walk::WalkOptions o = standing_start("flat", 0.5);
  std::vector<long long> ticks;
  long long mismatched = 0;
  o.observers.push_back([&](const walk::TickView& v) {
    ticks.push_back(v.state.tick);
    if (v.plant.tick() != v.state.tick) ++mismatched;  // the plant has not stepped past it
    if (v.controller.output().tau.size() != v.plant.model().num_joints()) ++mismatched;
  });
  const walk::WalkResult watched = walk::run_walk(o);
  o.observers.clear();
  const walk::WalkResult plain = walk::run_walk(o);
  ASSERT_STREQ(walk::to_string(watched.end), "completed") << watched.message;
  ASSERT_EQ(ticks.size(), 500u);
  for (size_t i = 0; i < ticks.size(); ++i) EXPECT_EQ(ticks[i], static_cast<long long>(i));
  EXPECT_EQ(mismatched, 0);
  EXPECT_EQ(watched.base.matrix(), plain.base.matrix());
}

TEST(WalkRunner, DurationIsThePlansEndPlusTheSettleTime) {
  walk::WalkOptions o;
  o.model = "flat";
  o.gait.steps = 1;
  o.gait.closing_step = false;
  o.gait.start_delay = 0.2;
  o.settle_time = 0.0;
  o.fall_height = 0.0;  // whatever the standing controller makes of a step
  o.slide_limit = 0.0;
  o.record_ticks = false;
  const walk::WalkResult r = walk::run_walk(o);
  // start delay + initial transfer 0.8 + swing 0.7 + final transfer 1.0
  EXPECT_NEAR(r.plan_end_time, 0.2 + 0.8 + 0.7 + 1.0, 1e-9);
  EXPECT_NEAR(r.duration, r.plan_end_time, 1e-9);
  EXPECT_TRUE(r.records.empty());
}

TEST(WalkRunner, TwoRunsEndInTheSameState) {
  const test::fs::path dir = test::scratch_dir("twice");
  for (const char* name : {"a.txt", "b.txt"}) {
    walk::WalkOptions o;
    o.model = "flat";
    o.duration = 1.5;  // 0.5 s into the walk: a new plan every tick
    o.final_state_path = (dir / name).string();
    walk::run_walk(o);
  }
  const std::string a = test::read_text(dir / "a.txt");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, test::read_text(dir / "b.txt"));
  test::fs::remove_all(dir);
}

}  // namespace
}  // namespace hallux
