// The plant's default one-tick step (one linearly implicit 1 ms step a tick)
// against the reference step (--explicit-stiffness: explicit contact and toe
// springs at 1/3 ms) and the finest, 0.25 ms: the paper's walk completes at
// each, and hallux-walk-report's numbers of the runs agree.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hallux/walk/walk_runner.hpp"
#include "hallux/walk_report/model_run.hpp"
#include "walk_test_support.hpp"

namespace hallux {
namespace {

walk_report::WalkMetrics walk_metrics(const std::string& model, bool implicit_stiffness, const test::fs::path& dir,
                                      double* plant_step, double integrator_step = 0.0) {
  walk::WalkOptions o;
  o.model = model;
  o.record_ticks = false;
  o.plant.implicit_stiffness = implicit_stiffness;
  o.plant.integrator_step = integrator_step;
  o.log_path =
      (dir / ("walk-" + std::to_string(implicit_stiffness) + "-" + std::to_string(integrator_step) + ".lcmlog"))
          .string();
  o.observers.push_back([plant_step](const walk::TickView& v) { *plant_step = v.plant.integrator_step(); });
  const walk::WalkResult r = walk::run_walk(o);
  EXPECT_STREQ(walk::to_string(r.end), "completed") << model << ": " << r.message;
  return walk_report::analyse_log(model, o.log_path, walk_report::MetricOptions{}, "--" + model).metrics;
}

class PlantStep : public ::testing::TestWithParam<std::string> {};

TEST_P(PlantStep, OneTickStepMatchesTheReferenceStep) {
  const std::string model = GetParam();
  const test::fs::path dir = test::scratch_dir("plant-step-" + model);
  double step = 0.0, reference_step = 0.0;
  const walk_report::WalkMetrics m = walk_metrics(model, true, dir, &step);
  const walk_report::WalkMetrics ref = walk_metrics(model, false, dir, &reference_step);
  double fine_step = 0.0;
  const walk_report::WalkMetrics fine = walk_metrics(model, false, dir, &fine_step, 0.25e-3);
  EXPECT_DOUBLE_EQ(step, 1e-3);
  EXPECT_NEAR(reference_step, 1e-3 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(fine_step, 0.25e-3);
  auto within = [&](const char* what, double value, double reference, double share, const char* at = "1/3 ms") {
    std::printf("[ measured ] %s %s: %.4f at 1 ms, %.4f at %s (%+.1f %%)\n", model.c_str(), what, value, reference, at,
                100.0 * (value / reference - 1.0));
    EXPECT_LE(std::abs(value - reference), share * std::abs(reference)) << model << " " << what;
  };
  const walk_report::StanceSummary &s = m.stance, &sr = ref.stance;
  ASSERT_EQ(s.stances.size(), sr.stances.size()) << "clean stances";
  // Contact-force peaks and the vertical stance numbers.  The largest raw
  // force is one tick's spike, and the 1/3 ms step has not converged on it
  // (flat: 2.41 BW against 1.66 at 0.25 ms and 1.55 at 1 ms), so against 0.25 ms.
  within("largest raw vertical force [BW]", s.max_raw_bw, fine.stance.max_raw_bw, 0.10, "0.25 ms");
  within("toe-off GRF z peak [N]", m.toe_off_fz_max, ref.toe_off_fz_max, 0.10);
  within("toe-off GRF x peak [N]", m.toe_off_fx_max, ref.toe_off_fx_max, 0.10);
  within("mean stance F1 [BW]", s.mean_points.f1.value, sr.mean_points.f1.value, 0.10);
  within("mean stance valley [BW]", s.mean_points.valley.value, sr.mean_points.valley.value, 0.10);
  within("mean stance F2 [BW]", s.mean_points.f2.value, sr.mean_points.f2.value, 0.10);
  within("weakest F2 [BW]", s.min_f2_bw, sr.min_f2_bw, 0.10);
  // The lift-off load is a few ticks' force as the foot leaves, a thirtieth
  // of the weight; it moves 5 % between 1/3 and 0.25 ms (flat 0.044 and
  // 0.042 BW), so against 0.25 ms.
  within("lift-off load [BW]", s.max_liftoff_load_bw, fine.stance.max_liftoff_load_bw, 0.10, "0.25 ms");
  within("RMS from people, vertical [BW]", s.rms_vertical_bw, sr.rms_vertical_bw, 0.10);
  within("RMS from people, fore-aft [BW]", s.rms_fore_aft_bw, sr.rms_fore_aft_bw, 0.10);
  // The fore-aft peaks are a tenth of the weight and the toe model's move
  // with the smallest change: measuring the pendulum's height from the soles
  // (a millimetre's difference) moved its propulsion at 1/3 ms from 0.136 to
  // 0.107 BW (0.125 at 0.25 ms).  So against the finest step, at 15 %.
  const walk_report::StanceSummary& sf = fine.stance;
  within("mean stance braking peak [BW]", s.mean_points.braking.value, sf.mean_points.braking.value, 0.15, "0.25 ms");
  within("mean stance propulsion peak [BW]", s.mean_points.propulsive.value, sf.mean_points.propulsive.value, 0.15,
         "0.25 ms");
  // The gait.
  within("2nd knee peak, mean [rad]", m.knee_peak_mean, ref.knee_peak_mean, 0.10);
  within("CoM height range [m]", m.com_z_range, ref.com_z_range, 0.10);
  within("distance walked [m]", m.distance, ref.distance, 0.02);
  within("energy per metre [J/m]", m.energy_per_metre, ref.energy_per_metre, 0.10);
  test::fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Models, PlantStep, ::testing::Values("toe", "flat"));

}  // namespace
}  // namespace hallux
