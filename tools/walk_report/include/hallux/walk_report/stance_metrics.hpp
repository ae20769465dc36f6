// The gait-lab view of a walk: every clean stance of both feet, forces in
// body weights against % of stance, characteristic points picked on the
// 20 Hz zero-lag low-passed force (as for the human data, docs/human-grf.md),
// raw peaks and transients apart, and the mean stance against the human band.
#pragma once

#include <string>
#include <vector>

#include "grf/characteristics.hpp"
#include "grf/profile.hpp"
#include "hallux/walk_report/walk_series.hpp"

namespace hallux::walk_report {

struct StanceOptions {
  double body_mass_kg = 0.0;         // 0: body weight from the standing start's ground force
  double liftoff_window_s = 0.020;   // the load a foot leaves with: max raw force in this last part
  double transient_fraction = 0.20;  // heel-strike transient searched in this first part of stance
  double skip_s = 0.5;               // raw peaks counted after this (the drop onto the contacts at t = 0)
};

// One clean stance: contact (raw vertical > 20 N, 0.1 s gaps joined) that
// starts and ends inside the analysed part of the walk.
struct StanceMetrics {
  int side = 0;                                      // 0 left, 1 right
  double t_on = 0.0, t_off = 0.0;                    // s
  grf::Stance profile;                               // filtered, BW, 101 points over 0-100 % stance
  grf::Characteristics points;                       // F1, valley, F2, braking, propulsion, crossover
  double raw_peak_bw = 0.0, raw_peak_percent = 0.0;  // largest raw vertical force
  double transient_bw = 0.0;  // heel-strike transient: largest raw minus filtered force early in stance
  double braking_impulse = 0.0, propulsive_impulse = 0.0;  // BW s, of the filtered fore-aft force
  double liftoff_load_bw = 0.0;                            // largest raw vertical force in the last liftoff_window_s
  double cop_travel_m = kNaN;  // centre of pressure at 90 % minus at 10 % of stance (world x)
};

struct StanceSummary {
  double body_weight_n = 0.0;
  std::string body_weight_source;  // how it was found
  std::vector<StanceMetrics> stances;
  grf::Profile mean;                                      // over the stances (n_stances 0 if none)
  grf::Characteristics mean_points;                       // of the mean profile
  double rms_vertical_bw = kNaN, rms_fore_aft_bw = kNaN;  // mean profile against the human mean
  double max_raw_bw = kNaN;                               // largest raw vertical force of either foot after skip_s
  double max_liftoff_load_bw = kNaN;
  double min_f2_bw = kNaN, min_propulsive_bw = kNaN;  // the weakest stance's
  double max_braking_bw = kNaN;                       // the weakest braking (least negative) stance's
};

// Stances of samples [0, end).
StanceSummary stance_summary(const WalkSeries& w, std::size_t end, const StanceOptions& options = {});

}  // namespace hallux::walk_report
