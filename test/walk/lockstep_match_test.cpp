// The in-process runner (hallux_walk_run over memq://) and the three
// processes (tools/hallux: hallux-plant, hallux-planner, hallux-controller on
// UDP multicast in a private network namespace) end in the same state, to the
// last bit, over the start of the walk: 1 s standing, then 1.5 s of the plan
// moving the ICP towards the first stance foot, a new plan every tick.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <map>
#include <set>

#include "hallux/joint_command_t.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/status_t.hpp"
#include "hallux/terrain/terrain_spec.hpp"
#include "hallux/walk/walk_runner.hpp"
#include "hallux/walking_plan_t.hpp"
#include "walk_test_support.hpp"

namespace hallux {
namespace {

constexpr double kSeconds = 2.5;

struct LogCounts {
  std::set<int64_t> states, plans, commands;
  std::string plant_end;  // the plant's "end" STATUS message
};

LogCounts read_log(const std::string& path) {
  LogCounts c;
  lcm::LogFile log(path, "r");
  EXPECT_TRUE(log.good()) << path;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    if (e->channel == "ROBOT_STATE") {
      robot_state_t m;
      m.decode(e->data, 0, e->datalen);
      c.states.insert(m.tick);
    } else if (e->channel == "WALKING_PLAN") {
      walking_plan_t m;
      m.decode(e->data, 0, e->datalen);
      c.plans.insert(m.tick);
    } else if (e->channel == "JOINT_COMMAND") {
      joint_command_t m;
      m.decode(e->data, 0, e->datalen);
      c.commands.insert(m.tick);
    } else if (e->channel == "STATUS") {
      status_t m;
      m.decode(e->data, 0, e->datalen);
      if (m.process == "hallux-plant" && m.code == "end") c.plant_end = m.message;
    }
  }
  return c;
}

class LockstepMatch : public ::testing::TestWithParam<std::string> {};

TEST_P(LockstepMatch, InProcessAndThreeProcessesEndInTheSameState) {
  const std::string model = GetParam();
  const test::fs::path dir = test::scratch_dir("match-" + model);

  walk::WalkOptions o;
  o.model = model;
  o.duration = kSeconds;
  o.final_state_path = (dir / "in-process.txt").string();
  o.log_path = (dir / "in-process.lcmlog").string();
  const walk::WalkResult r = walk::run_walk(o);
  ASSERT_STREQ(walk::to_string(r.end), "completed") << r.message;
  EXPECT_EQ(r.timing.ticks, 2500);

  const auto [rc, out] = test::run_command(
      test::launcher(model, kSeconds, dir, "--fall-height 0.5 --final-state " + (dir / "processes.txt").string()));
  ASSERT_EQ(rc, 0) << out;

  const std::string in_process = test::read_text(dir / "in-process.txt");
  const std::string processes = test::read_text(dir / "processes.txt");
  ASSERT_FALSE(in_process.empty());
  EXPECT_EQ(in_process, processes) << "final states differ (in-process vs three processes); plant said: " << out;

  // The runner's own log: every tick's state, plan and command, and the end.
  const LogCounts mine = read_log(o.log_path);
  EXPECT_EQ(mine.states.size(), 2500u);
  EXPECT_EQ(mine.plans.size(), 2500u);
  EXPECT_EQ(mine.commands.size(), 2500u);
  EXPECT_NE(mine.plant_end.find("finished at t=2.500 s"), std::string::npos) << mine.plant_end;
  // lcm-logger is a passive UDP observer (it may miss a datagram on a loaded
  // machine); the plant's exit 0 already says every tick got its command and plan.
  const LogCounts theirs = read_log((dir / "run.lcmlog").string());
  EXPECT_GE(theirs.plans.size(), 2475u);
  EXPECT_GE(theirs.commands.size(), 2475u);
  test::fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Models, LockstepMatch, ::testing::Values("flat", "toe"));

// tools/hallux --toe-stiffness/--toe-damping reach plant and controller alike,
// as WalkOptions' do: the same state, and not the one of the default spring.
TEST(LockstepMatchToe, ToeSpringOptionsReachPlantAndControllerAlike) {
  const test::fs::path dir = test::scratch_dir("spring");
  walk::WalkOptions o;
  o.model = "toe";
  o.duration = 0.5;
  o.record_ticks = false;
  o.final_state_path = (dir / "default.txt").string();
  walk::run_walk(o);
  o.plant.toe_stiffness = 200.0;
  o.plant.toe_damping = 0.4;
  o.final_state_path = (dir / "soft.txt").string();
  walk::run_walk(o);
  const auto [rc, out] = test::run_command(
      test::launcher("toe", 0.5, dir, "--fall-height 0.5 --final-state " + (dir / "processes.txt").string(),
                     "--no-log --toe-stiffness 200 --toe-damping 0.4"));
  ASSERT_EQ(rc, 0) << out;
  const std::string soft = test::read_text(dir / "soft.txt");
  EXPECT_EQ(soft, test::read_text(dir / "processes.txt"));
  EXPECT_NE(soft, test::read_text(dir / "default.txt")) << "the spring must make a difference";
  test::fs::remove_all(dir);
}

// tools/hallux --terrain reaches the plant (contact) and the planner (the
// first foothold on a block) as WalkOptions' terrain does.
TEST(LockstepMatchTerrain, TerrainOptionReachesPlantAndPlannerAlike) {
  const test::fs::path dir = test::scratch_dir("terrain");
  walk::WalkOptions o;
  o.model = "flat";
  o.duration = 2.6;  // to just after the first touchdown, on the block
  o.record_ticks = false;
  o.final_state_path = (dir / "flat.txt").string();
  walk::run_walk(o);
  o.plant.terrain = terrain::parse_terrain("step:0.3:0.05");
  o.final_state_path = (dir / "block.txt").string();
  const walk::WalkResult r = walk::run_walk(o);
  EXPECT_NEAR(r.feet[0].position.z() - r.feet[1].position.z(), 0.05, 0.01) << "the left foot is on the block";
  const auto [rc, out] = test::run_command(
      test::launcher("flat", 2.6, dir, "--fall-height 0.5 --final-state " + (dir / "processes.txt").string(),
                     "--no-log --terrain step:0.3:0.05"));
  ASSERT_EQ(rc, 0) << out;
  const std::string block = test::read_text(dir / "block.txt");
  EXPECT_EQ(block, test::read_text(dir / "processes.txt"));
  EXPECT_NE(block, test::read_text(dir / "flat.txt")) << "the terrain must make a difference";
  test::fs::remove_all(dir);
}

}  // namespace
}  // namespace hallux
