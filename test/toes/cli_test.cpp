// hallux-add-toes's command line: help, exit codes and error messages that
// say what is wrong and how to fix it.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hallux/toes/cli.hpp"
#include "hallux/toes/toe_split.hpp"

namespace {

const std::string kFlat = std::string(HALLUX_SOURCE_DIR) + "/plant/models/atlas_v3_flat.urdf";
const std::string kOut = std::string(HALLUX_BINARY_DIR) + "/test/toes/cli_test_out.urdf";

struct Result {
  int code;
  std::string out, err;
};

Result run(std::vector<std::string> args) {
  std::ostringstream out, err;
  const int code = hallux::toes::run_add_toes(args, out, err);
  return {code, out.str(), err.str()};
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(ToesCli, HelpListsTheOptions) {
  const Result r = run({"--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* o : {"--in", "--out", "--foot", "--toe-fraction", "--flexion-deg", "--extension-deg", "--damping"}) {
    EXPECT_TRUE(has(r.out, o)) << o;
  }
}

TEST(ToesCli, WritesTheModelAndReportsTheSplit) {
  std::remove(kOut.c_str());
  const Result r = run({"--in", kFlat, "--out", kOut});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "l_toe")) << r.out;
  EXPECT_TRUE(has(r.out, "r_leg_toe")) << r.out;
  std::ifstream written(kOut);
  std::stringstream s;
  s << written.rdbuf();
  EXPECT_EQ(s.str(), hallux::toes::add_toes_to_file(kFlat, {}));
}

TEST(ToesCli, MissingInputFile) {
  const Result r = run({"--in", "/nonexistent/flat.urdf", "--out", kOut});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "/nonexistent/flat.urdf")) << r.err;
  EXPECT_TRUE(has(r.err, "--in")) << r.err;
}

TEST(ToesCli, FootNotFound) {
  const Result r = run({"--in", kFlat, "--out", kOut, "--foot", "left_paw"});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "'left_paw' not found")) << r.err;
  EXPECT_TRUE(has(r.err, "--foot")) << r.err;
}

TEST(ToesCli, FootWithoutSoleBox) {
  const Result r = run({"--in", kFlat, "--out", kOut, "--foot", "pelvis"});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "'pelvis' has no <collision name=\"sole\">")) << r.err;
}

TEST(ToesCli, BadFraction) {
  for (const char* f : {"0", "1", "1.5", "-0.2", "abc", "0.25x"}) {
    const Result r = run({"--in", kFlat, "--out", kOut, "--toe-fraction", f});
    EXPECT_EQ(r.code, 2) << f;
    EXPECT_TRUE(has(r.err, "--toe-fraction")) << f << ": " << r.err;
  }
}

TEST(ToesCli, BadAnglesAndDamping) {
  EXPECT_EQ(run({"--in", kFlat, "--out", kOut, "--flexion-deg", "-5"}).code, 2);
  EXPECT_EQ(run({"--in", kFlat, "--out", kOut, "--extension-deg", "200"}).code, 2);
  EXPECT_EQ(run({"--in", kFlat, "--out", kOut, "--damping", "-1"}).code, 2);
}

TEST(ToesCli, UsageErrors) {
  EXPECT_TRUE(has(run({"--in", kFlat}).err, "--out"));
  EXPECT_TRUE(has(run({"--in", kFlat, "--out", kOut, "--bogus", "1"}).err, "unknown option \"--bogus\""));
  EXPECT_TRUE(has(run({"--in", kFlat, "--out"}).err, "--out needs a value"));
  EXPECT_EQ(run({}).code, 2);
}

TEST(ToesCli, MalformedXml) {
  const std::string bad = std::string(HALLUX_BINARY_DIR) + "/test/toes/malformed.urdf";
  std::ofstream(bad) << "<robot name=\"x\"><link name=\"a\"></robot>";
  const Result r = run({"--in", bad, "--out", kOut});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "not well-formed")) << r.err;
}

TEST(ToesCli, NoFootInModel) {
  const std::string none = std::string(HALLUX_BINARY_DIR) + "/test/toes/no_feet.urdf";
  std::ofstream(none) << "<robot name=\"x\"><link name=\"a\"/></robot>";
  const Result r = run({"--in", none, "--out", kOut});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "no link has a <collision name=\"sole\"> box")) << r.err;
}

TEST(ToesNames, DerivedFromTheFootName) {
  using hallux::toes::toe_names_for;
  EXPECT_EQ(toe_names_for("l_foot").link, "l_toe");
  EXPECT_EQ(toe_names_for("l_foot").joint, "l_leg_toe");
  EXPECT_EQ(toe_names_for("r_foot").joint, "r_leg_toe");
  EXPECT_EQ(toe_names_for("LeftFoot").link, "LeftToe");
  EXPECT_EQ(toe_names_for("LeftFoot").joint, "Left_leg_toe");
  EXPECT_EQ(toe_names_for("LF").link, "LF_toe");
  EXPECT_EQ(toe_names_for("LF").joint, "LF_leg_toe");
  EXPECT_EQ(toe_names_for("foot").joint, "leg_toe");
}
