// The grid: axes parsed and checked, walks expanded and named, settings
// turned into walk options; every bad input one error naming it.
#include <gtest/gtest.h>

#include <cmath>

#include "hallux/sweep/sweep_grid.hpp"

using namespace hallux::sweep;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Grid, ExpandsModelsTimesAxesLastAxisFastest) {
  const std::vector<WalkSpec> w = expand(
      {"toe", "flat"}, {parse_axis("step_length=0.4,0.6"), parse_axis("toe_stiffness=30,100,300")}, {{"steps", "3"}});
  ASSERT_EQ(w.size(), 12u);
  EXPECT_EQ(w[0].name(), "toe-step_length=0.4-toe_stiffness=30");
  EXPECT_EQ(w[1].name(), "toe-step_length=0.4-toe_stiffness=100");
  EXPECT_EQ(w[3].name(), "toe-step_length=0.6-toe_stiffness=30");
  EXPECT_EQ(w[6].name(), "flat-step_length=0.4-toe_stiffness=30");
  for (size_t i = 0; i < w.size(); ++i) {
    EXPECT_EQ(w[i].index, static_cast<int>(i));
    ASSERT_EQ(w[i].settings().size(), 3u);
    EXPECT_EQ(w[i].settings()[0], (Setting{"steps", "3"}));
  }
}

TEST(Grid, SettingsReachTheWalkOptions) {
  const hallux::walk::WalkOptions o = walk_options("flat", {{"step_length", "0.7"},
                                                            {"gait.swing_time", "0.45"},
                                                            {"toe_stiffness", "55"},
                                                            {"walking.k_icp", "2.9"},
                                                            {"push_force", "150"},
                                                            {"push_direction", "90"},
                                                            {"step_height", "0.15"},
                                                            {"duration", "3"}});
  EXPECT_EQ(o.model, "flat");
  EXPECT_DOUBLE_EQ(o.gait.step_length, 0.7);
  EXPECT_DOUBLE_EQ(o.gait.swing_time, 0.45);
  EXPECT_DOUBLE_EQ(o.plant.toe_stiffness, 55.0);
  EXPECT_DOUBLE_EQ(o.controller.balance.walking.k_icp, 2.9);
  EXPECT_DOUBLE_EQ(o.duration, 3.0);
  ASSERT_EQ(o.pushes.size(), 1u);
  EXPECT_DOUBLE_EQ(o.pushes[0].time, 4.0);
  EXPECT_DOUBLE_EQ(o.pushes[0].duration, 0.2);
  EXPECT_NEAR(o.pushes[0].force.x(), 0.0, 1e-9);
  EXPECT_NEAR(o.pushes[0].force.y(), 150.0, 1e-9);
  // The block from x = 1.25 m on: the ground there is 0.15 m up, before it flat.
  EXPECT_FALSE(o.plant.terrain.flat());
  EXPECT_NEAR(o.plant.terrain.height(2.0, 0.0), 0.15, 1e-12);
  EXPECT_NEAR(o.plant.terrain.height(0.5, 0.0), 0.0, 1e-12);
}

TEST(Grid, DefaultsAreThePapersWalk) {
  const hallux::walk::WalkOptions o = walk_options("toe", {});
  const hallux::walk::WalkOptions d;
  EXPECT_EQ(o.gait.step_length, d.gait.step_length);
  EXPECT_EQ(o.plant.toe_stiffness, d.plant.toe_stiffness);
  EXPECT_TRUE(o.pushes.empty());
  EXPECT_TRUE(o.plant.terrain.flat());
}

TEST(Grid, BadInputNamesTheProblem) {
  EXPECT_NE(error_of([] { parse_axis("step_lenght=0.4,0.5"); }).find("unknown key 'step_lenght'"), std::string::npos);
  EXPECT_NE(error_of([] { parse_axis("step_length"); }).find("expected KEY=V1,V2"), std::string::npos);
  EXPECT_NE(error_of([] { parse_axis("step_length=0.4,,0.5"); }).find("empty value"), std::string::npos);
  EXPECT_NE(error_of([] { parse_axis("step_length=0.4,0.4"); }).find("'0.4' given twice"), std::string::npos);
  EXPECT_NE(error_of([] { parse_models("toe,,flat"); }).find("empty model"), std::string::npos);
  EXPECT_NE(error_of([] { parse_models("toe,toe"); }).find("'toe' given twice"), std::string::npos);
  EXPECT_NE(error_of([] {
              expand({"toe"}, {parse_axis("toe_stiffness=abc")}, {});
            }).find("toe_stiffness=abc: 'abc' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of([] { expand({"toe"}, {parse_axis("step_length=fast")}, {}); }).find("step_length"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              expand({"toe"}, {parse_axis("steps=2"), parse_axis("steps=3")}, {});
            }).find("given twice"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              expand({"toe"}, {parse_axis("steps=2,3")}, {{"steps", "4"}});
            }).find("both a --grid axis and a --set value"),
            std::string::npos);
  EXPECT_NE(error_of([] { expand({"toe"}, {parse_axis("terrain=step:1:x")}, {}); }).find("step:1:x"),
            std::string::npos);
  EXPECT_NE(error_of([] { expand({"toe"}, {parse_axis("friction=0,0.5")}, {}); }).find("friction > 0"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              expand({"toe"}, {parse_axis("push_direction=90,-90")}, {});
            }).find("push_direction without push_force"),
            std::string::npos);
  EXPECT_EQ(error_of([] { expand({"toe"}, {parse_axis("push_force=0,150")}, {{"push_direction", "90"}}); }), "");
  EXPECT_NE(error_of([] { expand({"toe"}, {parse_axis("step_x=1,2")}, {}); }).find("step_x without step_height"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              expand({"toe"}, {parse_axis("step_height=0.1")}, {{"terrain", "step:1:0.1"}});
            }).find("either terrain or step_height"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_setting("push_force", "--set"); }).find("--set 'push_force': expected KEY=VALUE"),
            std::string::npos);
}

TEST(Grid, CommandsAreOneShellLineEach) {
  const std::vector<WalkSpec> w = expand({"toe"}, {parse_axis("terrain=step:1.2:0.1")}, {{"steps", "2"}});
  ASSERT_EQ(w.size(), 1u);
  const std::string line = shell_line(walk_arguments("/tmp/a b", w[0], false));
  EXPECT_EQ(line, "--out '/tmp/a b' --index 0 --model toe --set steps=2 --axis terrain=step:1.2:0.1 --no-lcm-log");
  EXPECT_EQ(shell_line({"it's"}), "'it'\\''s'");
}
