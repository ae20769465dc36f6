// Every human trial of docs/human-grf.md (the folder HALLUX_HUMAN_GRF_DIR)
// parses with its documented body mass and gives characteristic values inside
// the ranges measured from these very files.  Skips without the files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "grf/characteristics.hpp"
#include "grf/load.hpp"
#include "grf/resample.hpp"
#include "hallux/test/human_grf_files.hpp"

namespace fs = std::filesystem;

namespace hallux::grf {
namespace {

const fs::path kDir = test::human_grf_dir();
std::vector<fs::path> mot_files() { return test::human_grf_files(); }
#define SKIP_WITHOUT_SHARED() HALLUX_SKIP_WITHOUT_HUMAN_GRF()

// Body masses as docs/human-grf.md states them per file (kg), written out here
// independently of the library's table so a typo there is caught.
const std::map<std::string, double> kDocumentedMass = {
    {"opensim_gait2354_subject01_walk1_grf", 72.6},
    {"loadedwalking_subject11_noload_free_trial03_grf", 85.0668},
    {"loadedwalking_subject05_noload_free_trial03_grf", 112.43},
    {"schreiber2019_2014001", 67.0},
    {"schreiber2019_2014007", 65.0},
    {"schreiber2019_2014014", 92.0},
    {"schreiber2019_2014015", 67.0},
    {"schreiber2019_2014022", 59.8},
    {"schreiber2019_2015026", 51.5},
    {"schreiber2019_2015032", 50.8},
    {"schreiber2019_2015035", 81.5},
};

double documented_mass(const std::string& stem) {
  for (const auto& [key, kg] : kDocumentedMass)
    if (stem.rfind(key, 0) == 0) return kg;
  return -1;
}

struct Range {
  double lo, hi;
};

// Per-stance bounds: the min-max over the 39 stances docs/human-grf.md lists
// (F1 0.94-1.49, valley 0.36-0.90, F2 1.03-1.45, braking -0.371 to -0.081,
// propulsive 0.098-0.344, stance 0.450-0.822 s; timings F1 20-33 %, valley
// 39-56 %, F2 74-81 %, braking 16-22 %, propulsive 83-90 %), widened by a
// small margin for filter and grid differences.
constexpr Range kF1{0.90, 1.55}, kValley{0.30, 0.95}, kF2{1.00, 1.50};
constexpr Range kBraking{-0.40, -0.07}, kPropulsive{0.09, 0.37}, kStanceS{0.43, 0.85};
constexpr Range kF1At{18, 35}, kValleyAt{36, 58}, kF2At{72, 83}, kBrakingAt{14, 24}, kPropAt{81, 92};

#define EXPECT_IN(v, r) \
  EXPECT_TRUE((v) >= (r).lo && (v) <= (r).hi) << #v " = " << (v) << " not in [" << (r).lo << ", " << (r).hi << "]"

TEST(GrfHumanFiles, EveryFileParsesWithDocumentedMassAndPlausibleStances) {
  SKIP_WITHOUT_SHARED();
  const auto files = mot_files();
  ASSERT_FALSE(files.empty()) << "no .mot files in " << kDir;
  for (const auto& f : files) {
    SCOPED_TRACE(f.filename().string());
    const GrfTrial t = load_grf(f.string());
    const double kg = documented_mass(f.stem().string());
    ASSERT_GT(kg, 0) << "test knows no documented mass for this file; add it from docs/human-grf.md";
    EXPECT_NEAR(t.body_mass_kg, kg, 1e-9);
    // docs/human-grf.md lists one clean stance per foot per file, except subject 11
    // (B1), whose right foot has two.
    EXPECT_EQ(t.stances.size(), f.stem().string().find("subject11") != std::string::npos ? 3u : 2u);
    bool left = false, right = false;
    for (const auto& s : t.stances) {
      SCOPED_TRACE(s.channel + " at " + std::to_string(s.t_on) + " s");
      left |= s.foot == Foot::left;
      right |= s.foot == Foot::right;
      EXPECT_IN(s.duration(), kStanceS);
      const auto c = characteristics(percent_grid(s.vertical.size()), s.vertical, s.fore_aft);
      EXPECT_IN(c.f1.value, kF1);
      EXPECT_IN(c.valley.value, kValley);
      EXPECT_IN(c.f2.value, kF2);
      EXPECT_IN(c.braking.value, kBraking);
      EXPECT_IN(c.propulsive.value, kPropulsive);
      EXPECT_IN(c.f1.percent, kF1At);
      EXPECT_IN(c.valley.percent, kValleyAt);
      EXPECT_IN(c.f2.percent, kF2At);
      EXPECT_IN(c.braking.percent, kBrakingAt);
      EXPECT_IN(c.propulsive.percent, kPropAt);
    }
    EXPECT_TRUE(left && right) << "expected one stance of each foot";
  }
}

// Pooled over all files, the means must match the "ALL" row of docs/human-grf.md
// (39 stances: stance 0.649 s, F1 1.12, valley 0.72, F2 1.19, braking -0.182,
// propulsive 0.210 BW) to within a few hundredths, which a wrong mass, foot,
// axis or normalisation would break.
TEST(GrfHumanFiles, PooledMeansMatchTheDocumentedSummary) {
  SKIP_WITHOUT_SHARED();
  std::vector<Stance> all;
  for (const auto& f : mot_files())
    for (auto& s : load_grf(f.string()).stances) all.push_back(std::move(s));
  ASSERT_EQ(all.size(), 39u);
  double f1 = 0, valley = 0, f2 = 0, brake = 0, prop = 0;
  for (const auto& s : all) {
    const auto c = characteristics(percent_grid(s.vertical.size()), s.vertical, s.fore_aft);
    f1 += c.f1.value / 39;
    valley += c.valley.value / 39;
    f2 += c.f2.value / 39;
    brake += c.braking.value / 39;
    prop += c.propulsive.value / 39;
  }
  EXPECT_NEAR(f1, 1.12, 0.02);
  EXPECT_NEAR(valley, 0.72, 0.02);
  EXPECT_NEAR(f2, 1.19, 0.02);
  EXPECT_NEAR(brake, -0.182, 0.01);
  EXPECT_NEAR(prop, 0.210, 0.01);
  const Profile p = average(all);
  EXPECT_NEAR(p.stance_s_mean, 0.649, 0.005);
  EXPECT_NEAR(p.stance_s_sd, 0.099, 0.005);
}

// Foot selection on the plate files uses the documented plate->foot map:
// docs/human-grf.md lists schreiber2019_2014007_C5_04 plate 1 = right, plate 2 = left.
TEST(GrfHumanFiles, PlateFootMapping) {
  SKIP_WITHOUT_SHARED();
  GrfOptions o;
  o.foot = Foot::right;
  const auto t = load_grf((kDir / "schreiber2019_2014007_C5_04_grf.mot").string(), o);
  ASSERT_EQ(t.stances.size(), 1u);
  EXPECT_EQ(t.stances[0].channel, "plate 1");
  EXPECT_NEAR(t.stances[0].t_on, 0.559, 0.002);
  EXPECT_NEAR(t.stances[0].t_off, 1.159, 0.002);
}

}  // namespace
}  // namespace hallux::grf
