// The --terrain forms and their errors: each names the input (spec or
// file:line) and what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "hallux/terrain/terrain_message.hpp"
#include "hallux/terrain/terrain_spec.hpp"

namespace hallux::terrain {
namespace {

std::string error_of(const std::string& text, const std::string& source = "walk.terrain") {
  std::istringstream in(text);
  try {
    read_terrain(in, source);
  } catch (const TerrainError& e) {
    return e.what();
  }
  return "";
}

std::string spec_error(const std::string& spec) {
  try {
    parse_terrain(spec);
  } catch (const TerrainError& e) {
    return e.what();
  }
  return "";
}

TEST(TerrainSpec, FlatAndZeroStepAreTheFlatGround) {
  EXPECT_TRUE(parse_terrain("flat").flat());
  EXPECT_TRUE(parse_terrain("").flat());
  EXPECT_TRUE(parse_terrain("step:1.0:0").flat());
  EXPECT_EQ(Terrain().height(3.0, -2.0), 0.0);
}

TEST(TerrainSpec, StepUpAndDown) {
  const Terrain up = parse_terrain("step:1.25:0.15");
  ASSERT_EQ(up.boxes().size(), 1u);
  EXPECT_EQ(up.source(), "step:1.25:0.15");
  EXPECT_EQ(up.height(1.0, 0.0), 0.0);
  EXPECT_EQ(up.height(1.25, 0.0), 0.15);  // the block starts at X
  EXPECT_EQ(up.height(50.0, -3.0), 0.15);
  const Terrain down = parse_terrain("step:1.25:-0.15");
  EXPECT_EQ(down.height(1.3, 0.2), -0.15);
  EXPECT_EQ(down.height(1.2, 0.2), 0.0);
}

TEST(TerrainSpec, BadStepSpecsSayTheForm) {
  for (const char* bad : {"step:1.25", "step:a:0.1", "step:1:0.1:3", "step:nan:0.1", "step:1:inf", "step:"}) {
    SCOPED_TRACE(bad);
    const std::string e = spec_error(bad);
    EXPECT_NE(e.find("step:X:H"), std::string::npos) << e;
    EXPECT_NE(e.find(bad), std::string::npos) << e;
  }
  EXPECT_NE(spec_error("step:1:3").find("out of range"), std::string::npos);
  EXPECT_NE(spec_error("/no/such/terrain.txt").find("no such file"), std::string::npos);
}

TEST(TerrainSpec, FileOfBoxes) {
  std::istringstream in(
      "# two blocks and a pit\n"
      "1.0 1.5 -0.5 0.5 0.10   # first block\n"
      "\n"
      "1.5 2.0 -0.5 0.5 0.20\n"  // shares an edge with the first
      "3.0 3.5 -1 1 -0.1\n");
  const Terrain t = read_terrain(in, "stairs.terrain");
  ASSERT_EQ(t.boxes().size(), 3u);
  EXPECT_EQ(t.height(1.2, 0.0), 0.10);
  EXPECT_EQ(t.height(1.5, 0.0), 0.20);
  EXPECT_EQ(t.height(3.2, 0.9), -0.1);
  EXPECT_EQ(t.height(2.5, 0.0), 0.0);
  EXPECT_EQ(t.height(1.2, 0.5), 0.0);  // y1 is outside
  EXPECT_EQ(t.box_at(1.7, 0.0), 1);
}

TEST(TerrainSpec, FileErrorsNameFileLineAndProblem) {
  struct Case {
    const char* text;
    const char* expect;
  } cases[] = {
      {"1 2 0 1\n", "walk.terrain:1: expected 5 numbers"},
      {"# ok\n1 2 0 1 0.1 7\n", "walk.terrain:2: expected 5 numbers"},
      {"1 2 0 one 0.1\n", "walk.terrain:1: y1 = 'one' is not a finite number"},
      {"1 2 0 1 nan\n", "walk.terrain:1: z_top = 'nan' is not a finite number"},
      {"1 2 0 1 0.1x\n", "walk.terrain:1: z_top = '0.1x'"},
      {"1 inf 0 1 0.1\n", "walk.terrain:1: x1 = 'inf'"},
      {"2 1 0 1 0.1\n", "walk.terrain:1: x0 = 2 is not below x1 = 1"},
      {"1 2 1 1 0.1\n", "walk.terrain:1: y0 = 1 is not below y1 = 1"},
      {"1 2 0 1 0.1\n\n1.5 3 0.5 2 0.2\n", "walk.terrain:3: overlaps walk.terrain:1"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const std::string e = error_of(c.text);
    EXPECT_NE(e.find(c.expect), std::string::npos) << e;
  }
}

TEST(TerrainSpec, FileThroughTheSpec) {
  const std::string path = ::testing::TempDir() + "/terrain_spec_test.terrain";
  std::ofstream(path) << "0.8 1.4 -1 1 0.05\n";
  const Terrain t = parse_terrain(path);
  EXPECT_EQ(t.source(), path);
  EXPECT_EQ(t.height(1.0, 0.0), 0.05);
  std::ofstream(path) << "0.8 1.4 -1 1\n";
  EXPECT_NE(spec_error(path).find(path + ":1: expected 5 numbers"), std::string::npos);
  std::remove(path.c_str());
}

TEST(TerrainSpec, HeightsUnderASole) {
  const Terrain t = parse_terrain("step:1.25:0.15");
  // A 26 cm sole centred on the edge spans both levels; one clear of it does not.
  const HeightRange across = t.heights_under({1.25, 0.1}, 0.0, -0.13, 0.13, 0.06);
  EXPECT_EQ(across.low, 0.0);
  EXPECT_EQ(across.high, 0.15);
  EXPECT_FALSE(across.level());
  EXPECT_TRUE(t.heights_under({1.5, 0.1}, 0.0, -0.13, 0.13, 0.06).level());
  // Turned 90 degrees the sole reaches 13 cm along y, not x.
  EXPECT_TRUE(t.heights_under({1.35, 0.0}, M_PI / 2, -0.13, 0.13, 0.06).level());
}

TEST(TerrainMessage, RoundTrip) {
  std::istringstream in("1 2 -1 1 0.1\n2 3 -1 1 -0.2\n");
  const Terrain t = read_terrain(in, "two.terrain");
  const terrain_t m = to_message(t, 7, 42);
  EXPECT_EQ(m.run_id, 7);
  EXPECT_EQ(m.utime, 42);
  EXPECT_EQ(m.num_boxes, 2);
  const Terrain back = from_message(m);
  ASSERT_EQ(back.boxes().size(), 2u);
  EXPECT_EQ(back.source(), "two.terrain");
  EXPECT_EQ(back.boxes()[1].top, -0.2);
  terrain_t broken = m;
  broken.num_boxes = 3;
  EXPECT_THROW(from_message(broken), TerrainError);
}

}  // namespace
}  // namespace hallux::terrain
