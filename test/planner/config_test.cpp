// Config and footstep files: good input parses, bad input names the line,
// the key and the fix.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "hallux/planner/config_file.hpp"
#include "hallux/planner/footstep_file.hpp"

namespace hallux::planner {
namespace {

std::string error_of(const std::string& text) {
  GaitParameters p;
  std::istringstream in(text);
  try {
    read_config(in, "gait.cfg", p);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsAreThePapers) {
  const GaitParameters p;
  EXPECT_EQ(p.steps, 5);
  EXPECT_DOUBLE_EQ(p.step_length, 0.5);
  EXPECT_DOUBLE_EQ(p.swing_height, 0.15);
  EXPECT_DOUBLE_EQ(p.swing_time, 0.70);
  EXPECT_DOUBLE_EQ(p.transfer_time, 0.25);
  EXPECT_EQ(p.first_side, kLeft);
  EXPECT_TRUE(p.closing_step);
  EXPECT_EQ(p.preview_steps, 4);
  EXPECT_NO_THROW(p.validate());
}

TEST(Config, ReadsKeysAndComments) {
  GaitParameters p;
  std::istringstream in(
      "# a gait\nsteps = 3\n  step_length=0.4  # shorter\n\nfirst_foot = right\nclosing_step = false\n");
  read_config(in, "gait.cfg", p);
  EXPECT_EQ(p.steps, 3);
  EXPECT_DOUBLE_EQ(p.step_length, 0.4);
  EXPECT_EQ(p.first_side, kRight);
  EXPECT_FALSE(p.closing_step);
  EXPECT_DOUBLE_EQ(p.swing_time, 0.70);  // untouched
}

TEST(Config, NamesItsKeys) {
  const std::vector<std::string> names = parameter_names();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const char* key : {"steps", "step_length", "swing_time", "first_foot", "turn_deg", "step_adjust"}) {
    EXPECT_TRUE(has_parameter(key)) << key;
    EXPECT_NE(std::find(names.begin(), names.end(), key), names.end()) << key;
  }
  EXPECT_FALSE(has_parameter("first_side"));  // the field's name; the key is first_foot
  EXPECT_FALSE(has_parameter("step_lenght"));
  // Every name is a key set_parameter takes.
  for (const std::string& key : names) {
    GaitParameters p;
    try {
      set_parameter(p, key, "1");
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
    }
  }
}

TEST(Config, BadInputGivesAClearError) {
  EXPECT_NE(error_of("steps = 5\nswing_hieght = 0.1\n").find("gait.cfg:2: unknown key 'swing_hieght'"),
            std::string::npos);
  EXPECT_EQ(error_of("swing_height = 0.1\nswing_height = 0.12\n"), "");  // the last one wins
  EXPECT_NE(error_of("swing_time = fast\n").find("gait.cfg:1: swing_time = 'fast': not a number"), std::string::npos);
  EXPECT_NE(error_of("steps = 2.5\n").find("not a whole number"), std::string::npos);
  EXPECT_NE(error_of("first_foot = middle\n").find("expected left or right"), std::string::npos);
  EXPECT_NE(error_of("step_length 0.5\n").find("gait.cfg:1: expected 'key = value'"), std::string::npos);
  EXPECT_NE(error_of("transfer_time = 0\n").find("transfer_time = 0.000000: must be 0.05..20 s"), std::string::npos);
  EXPECT_NE(error_of("closing_step = maybe\n").find("expected true or false"), std::string::npos);
  GaitParameters p;
  try {
    read_config_file("/nonexistent/gait.cfg", p);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open config file '/nonexistent/gait.cfg'"), std::string::npos);
  }
}

TEST(FootstepFile, ReadsStepsAndRejectsBadLines) {
  std::istringstream in("replace = false\nleft 0.5 0.1\nright 1.0 -0.1 10\nleft 1.5 0.1 0 0.1 0.8 0.3 # slow\n");
  const FootstepList l = read_footsteps(in, "steps.txt", GaitParameters{});
  EXPECT_FALSE(l.replace);
  ASSERT_EQ(l.steps.size(), 3u);
  EXPECT_EQ(l.steps[1].foothold.side, kRight);
  EXPECT_NEAR(l.steps[1].foothold.yaw, 10 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(l.steps[0].swing_time, 0.70);
  EXPECT_DOUBLE_EQ(l.steps[2].transfer_time, 0.3);
  auto error = [](const std::string& text) {
    std::istringstream s(text);
    try {
      read_footsteps(s, "steps.txt", GaitParameters{});
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("middle 0 0\n").find("steps.txt:1: a step starts with left or right"), std::string::npos);
  EXPECT_NE(error("left 0 x\n").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(error("left 0 0 1 2\n").find("got 4 numbers"), std::string::npos);
  EXPECT_NE(error("# nothing\n").find("no steps"), std::string::npos);
}

}  // namespace
}  // namespace hallux::planner
