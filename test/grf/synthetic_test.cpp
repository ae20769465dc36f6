// Known half-sine stances written as CSV and .mot must come back with the
// right count, durations and normalised peaks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "grf/characteristics.hpp"
#include "grf/error.hpp"
#include "grf/load.hpp"
#include "grf/resample.hpp"
#include "synthetic_files.hpp"

namespace hallux::grf {
namespace {

using test::Synthetic;

// Two full stances, a stance cut by the file start and a 0.1 s tap.
Synthetic walking() {
  Synthetic s;
  s.stances = {{-0.2, 0.5, 1.0, 0.1}, {0.5, 0.60, 1.2, 0.2}, {1.4, 0.70, 1.1, 0.15}, {2.5, 0.10, 0.5, 0}};
  return s;
}

GrfOptions raw() {
  GrfOptions o;
  o.lowpass_hz = 0;  // exact half sines: no filter to blur them
  return o;
}

void expect_half_sines(const GrfTrial& t, const Synthetic& s) {
  ASSERT_EQ(t.stances.size(), 2u) << "edge stance and short tap must be dropped";
  const double bw = s.mass_kg * kGravity;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& want = s.stances[k + 1];
    const auto& got = t.stances[k];
    SCOPED_TRACE("stance " + std::to_string(k));
    EXPECT_NEAR(got.duration(), test::above_threshold(want.duration, want.peak_bw * bw, 20.0), 1e-4);
    EXPECT_NEAR(got.body_weight_n, bw, 1e-9);
    ASSERT_EQ(got.vertical.size(), 101u);
    const double peak = *std::max_element(got.vertical.begin(), got.vertical.end());
    EXPECT_NEAR(peak, want.peak_bw, 1e-3);
    // Mid-stance sample sits at the sine's crest (the window is symmetric).
    EXPECT_NEAR(got.vertical[50], want.peak_bw, 1e-3);
    // Ends are at the threshold, 20 N.
    EXPECT_NEAR(got.vertical.front(), 20.0 / bw, 2e-3);
    EXPECT_NEAR(got.vertical.back(), 20.0 / bw, 2e-3);
    const auto c = characteristics(percent_grid(101), got.vertical, got.fore_aft);
    EXPECT_NEAR(c.braking.value, -want.fore_aft_bw, 5e-3);
    EXPECT_NEAR(c.braking.percent, 25.0, 2.0);
    EXPECT_NEAR(c.propulsive.value, want.fore_aft_bw, 5e-3);
    EXPECT_NEAR(c.propulsive.percent, 75.0, 2.0);
    EXPECT_NEAR(c.crossover_percent, 50.0, 0.5);
  }
}

TEST(GrfSynthetic, CsvHalfSinesReadBack) {
  const Synthetic s = walking();
  GrfOptions o = raw();
  o.body_mass_kg = s.mass_kg;
  const auto t = load_grf(test::write_csv("walk.csv", s), o);
  EXPECT_EQ(t.layout, "csv-zup");
  EXPECT_EQ(t.mass_source, "option");
  EXPECT_NEAR(t.sample_hz, 1000.0, 1e-6);
  expect_half_sines(t, s);
}

TEST(GrfSynthetic, MotHalfSinesReadBackWithMassFromHeader) {
  const Synthetic s = walking();
  const auto t = load_grf(test::write_mot("walk.mot", s, {"body_mass_kg=70"}), raw());
  EXPECT_EQ(t.layout, "opensim-r-l");
  EXPECT_EQ(t.mass_source, "file header");
  EXPECT_DOUBLE_EQ(t.body_mass_kg, 70.0);
  expect_half_sines(t, s);
  for (const auto& st : t.stances) EXPECT_EQ(st.foot, Foot::right);
}

TEST(GrfSynthetic, CsvMassFromCommentHeader) {
  const auto t = load_grf(test::write_csv("walk_mass.csv", walking(), {"mass: 70 kg"}), raw());
  EXPECT_DOUBLE_EQ(t.body_mass_kg, 70.0);
}

TEST(GrfSynthetic, FootSelection) {
  const Synthetic s = walking();
  const auto path = test::write_mot("walk_feet.mot", s, {"body_mass_kg=70"});
  GrfOptions o = raw();
  o.foot = Foot::right;
  EXPECT_EQ(load_grf(path, o).stances.size(), 2u);
  o.foot = Foot::left;  // the left channel is all zero
  EXPECT_THROW(load_grf(path, o), GrfError);
}

TEST(GrfSynthetic, LowPassKeepsPeaksOfSmoothStances) {
  const Synthetic s = walking();
  GrfOptions o;  // default 20 Hz
  o.body_mass_kg = s.mass_kg;
  const auto t = load_grf(test::write_csv("walk_filtered.csv", s), o);
  ASSERT_EQ(t.stances.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const double peak = *std::max_element(t.stances[k].vertical.begin(), t.stances[k].vertical.end());
    EXPECT_NEAR(peak, s.stances[k + 1].peak_bw, 0.01 * s.stances[k + 1].peak_bw);
  }
}

TEST(GrfSynthetic, AverageOfStances) {
  const Synthetic s = walking();
  GrfOptions o = raw();
  o.body_mass_kg = s.mass_kg;
  const auto p = average(load_grf(test::write_csv("walk_avg.csv", s), o).stances);
  EXPECT_EQ(p.n_stances, 2u);
  EXPECT_NEAR(p.vertical_mean[50], (1.2 + 1.1) / 2, 1e-3);
  // SD of two values a, b is |a - b| / sqrt(2).
  EXPECT_NEAR(p.vertical_sd[50], 0.1 / std::sqrt(2.0), 1e-3);
  EXPECT_DOUBLE_EQ(p.percent.back(), 100.0);
}

TEST(GrfSynthetic, ForeAftSignOptions) {
  Synthetic s = walking();
  for (auto& st : s.stances) st.fore_aft_bw = -st.fore_aft_bw;  // walking towards -x
  GrfOptions o = raw();
  o.body_mass_kg = s.mass_kg;
  const auto path = test::write_csv("walk_backwards.csv", s);
  EXPECT_GT(load_grf(path, o).stances[0].fore_aft[25], 0.0) << "plus_x keeps the file's sign";
  for (auto sign : {ForeAftSign::minus_x, ForeAftSign::braking_first}) {
    o.fore_aft = sign;
    const auto t = load_grf(path, o);
    EXPECT_LT(t.stances[0].fore_aft[25], 0.0);
    EXPECT_TRUE(t.stances[0].fore_aft_flipped);
  }
}

}  // namespace
}  // namespace hallux::grf
