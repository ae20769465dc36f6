// Every refusal is one sentence naming the file (and column) and the fix.
#include <gtest/gtest.h>

#include <string>

#include "grf/error.hpp"
#include "grf/load.hpp"
#include "synthetic_files.hpp"

namespace hallux::grf {
namespace {

// Prints the whole message when a piece is missing.
#define EXPECT_HAS(msg, piece) EXPECT_NE((msg).find(piece), std::string::npos) << (msg)

std::string message_of(const std::string& path, const GrfOptions& o = {}) {
  try {
    load_grf(path, o);
  } catch (const GrfError& e) {
    return e.what();
  }
  return "(no error)";
}

test::Synthetic one_stance() {
  test::Synthetic s;
  s.length_s = 1.5;
  s.stances = {{0.4, 0.6, 1.2, 0.2}};
  return s;
}

TEST(GrfErrors, MissingFile) {
  const std::string m = message_of("/nonexistent/dir/trial_grf.mot");
  EXPECT_HAS(m, "/nonexistent/dir/trial_grf.mot");
  EXPECT_HAS(m, "check the path");
}

TEST(GrfErrors, UnknownLayoutListsColumnsFound) {
  const auto path = test::write_text("odd.csv", "t,force_a,force_b\n0,1,2\n0.1,1,2\n0.2,1,2\n");
  const std::string m = message_of(path);
  EXPECT_HAS(m, path);
  EXPECT_HAS(m, "found columns: t, force_a, force_b");
  EXPECT_HAS(m, "--vertical-col");
}

TEST(GrfErrors, NamedColumnMissing) {
  GrfOptions o;
  o.body_mass_kg = 70;
  o.columns.vertical = "Fz_N";
  const auto path = test::write_csv("named.csv", one_stance());
  const std::string m = message_of(path, o);
  EXPECT_HAS(m, "no column 'Fz_N'");
  EXPECT_HAS(m, "found: time, fx, fy, fz");
  EXPECT_HAS(m, "--vertical-col");
}

TEST(GrfErrors, MissingTimeColumn) {
  const auto path = test::write_text("notime.csv", "fx,fy,fz\n0,0,0\n0,0,0\n0,0,0\n");
  GrfOptions o;
  o.body_mass_kg = 70;
  const std::string m = message_of(path, o);
  EXPECT_HAS(m, "no column 'time'");
  EXPECT_HAS(m, "--time-col");
}

TEST(GrfErrors, NoStanceSaysThresholdAndMaxForce) {
  test::Synthetic s = one_stance();
  s.stances[0].peak_bw = 15.0 / (70 * 9.81);  // peaks at 15 N, below the 20 N threshold
  GrfOptions o;
  o.body_mass_kg = 70;
  o.lowpass_hz = 0;
  const std::string m = message_of(test::write_csv("weak.csv", s), o);
  EXPECT_HAS(m, "no stance found");
  EXPECT_HAS(m, "above 20 N");
  EXPECT_HAS(m, "max seen 15.0 N");
  EXPECT_HAS(m, "--threshold");
}

TEST(GrfErrors, NoStanceCountsEdgeCutRuns) {
  test::Synthetic s = one_stance();
  s.stances[0].t0 = -0.1;  // already in contact at the first sample
  GrfOptions o;
  o.body_mass_kg = 70;
  EXPECT_HAS(message_of(test::write_csv("edge.csv", s), o), "1 runs cut by the file edges");
}

TEST(GrfErrors, BodyMassUnknownNamesTheOption) {
  const auto path = test::write_csv("nomass.csv", one_stance());
  const std::string m = message_of(path);
  EXPECT_HAS(m, "cannot determine the body mass");
  EXPECT_HAS(m, path);
  EXPECT_HAS(m, "--body-mass");
}

TEST(GrfErrors, ForcesNotInNewtons) {
  GrfOptions o;
  o.body_mass_kg = 70;
  o.force_scale = 1000;  // told the file is in kN, but it is in N
  const std::string m = message_of(test::write_csv("kn.csv", one_stance()), o);
  EXPECT_HAS(m, "forces are not in N");
  EXPECT_HAS(m, "--force-scale");
}

TEST(GrfErrors, ForcesTooSmallForAStanceHintAtUnits) {
  GrfOptions o;
  o.body_mass_kg = 70;
  o.force_scale = 0.001;  // told the file is in mN, or a kN file read as N
  const std::string m = message_of(test::write_csv("kn_small.csv", one_stance()), o);
  EXPECT_HAS(m, "max seen 0.8 N");
  EXPECT_HAS(m, "--force-scale");
}

TEST(GrfErrors, UpsideDownVerticalAxis) {
  GrfOptions o;
  o.body_mass_kg = 70;
  o.force_scale = -1;  // flips every axis, so vertical points down
  const std::string m = message_of(test::write_csv("down.csv", one_stance()), o);
  EXPECT_HAS(m, "mostly negative");
  EXPECT_HAS(m, "--up");
}

TEST(GrfErrors, NonNumericCellNamesLineAndColumn) {
  const auto path = test::write_text("text.csv", "time,fx,fy,fz\n0,0,0,0\n0.001,0,abc,0\n");
  const std::string m = message_of(path);
  EXPECT_HAS(m, "line 3 column 'fy'");
  EXPECT_HAS(m, "'abc'");
}

TEST(GrfErrors, PlateFeetUnknown) {
  const auto path =
      test::write_text("plates.mot",
                       "x\nendheader\ntime\tground_force_1_vx\tground_force_1_vy\tground_force_1_vz\n0\t0\t0\t0\n"
                       "0.1\t0\t0\t0\n0.2\t0\t0\t0\n");
  GrfOptions o;
  o.body_mass_kg = 70;
  o.foot = Foot::left;
  const std::string m = message_of(path, o);
  EXPECT_HAS(m, "which foot is on plate 1");
  EXPECT_HAS(m, "--plate-feet");
}

}  // namespace
}  // namespace hallux::grf
