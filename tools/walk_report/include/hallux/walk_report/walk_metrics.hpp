// The comparison table's numbers for one run (definitions in report.md, and
// next to each field here).
#pragma once

#include <vector>

#include "hallux/walk_report/gait_events.hpp"
#include "hallux/walk_report/run_outcome.hpp"
#include "hallux/walk_report/stance_metrics.hpp"
#include "hallux/walk_report/walk_series.hpp"

namespace hallux::walk_report {

struct MetricOptions {
  double contact_hold = 0.010;     // s a contact change must last (chatter filter)
  double toe_off_fraction = 0.30;  // last part of a stance searched for the toe-off GRF peak
  StanceOptions stance;
};

// Second knee-angle peak of one left step: the maximum left knee angle from a
// left heel strike to the end of the double support that follows it, i.e. the
// right foot's next toe-off (or the next left toe-off, or the end of the
// analysed part, whichever comes first).
struct KneePeak {
  double t_strike = 0.0;
  double t = 0.0;       // when the maximum occurs
  double angle = 0.0;   // rad
  bool closed = false;  // the window ended at a right toe-off
};

// Toe-off GRF of one complete left stance: maxima of the left-foot GRF
// (sole + toe link, 20 Hz zero-lag low-pass) x and z over the stance's last
// toe_off_fraction of time.
struct ToeOffGrf {
  double t_strike = 0.0, t_toe_off = 0.0;
  double fx = 0.0, fz = 0.0;  // N
};

struct WalkMetrics {
  RunOutcome outcome;
  WalkingWindow window;
  // Samples [0, analysed_end) are analysed ("what was walked"): all of a
  // completed run; of one that fell, failed or was cut short, up to the
  // start of the step it did not finish (the first swing after the last
  // touchdown; the last touchdown itself if none follows), or all of it if
  // it never touched down.
  std::size_t analysed_end = 0;
  double t_analysed_end = 0.0;
  double distance = 0.0;  // m, CoM x at analysed_end - 1 minus at the first sample
  // CoM height over the walking window (first swing start .. last touchdown,
  // clipped to the analysed part).
  double t_window_begin = 0.0, t_window_end = 0.0;
  double com_z_mean = 0.0, com_z_min = 0.0, com_z_max = 0.0, com_z_range = 0.0;
  std::vector<ContactEvent> left_events, right_events;  // of the whole log (figures)
  std::vector<KneeTransition> left_knee_transitions;    // of the whole log (figures)
  std::vector<KneePeak> knee_peaks;                     // one per left heel strike in the analysed part
  double knee_peak_mean = kNaN, knee_peak_max = kNaN;
  std::vector<ToeOffGrf> toe_off;  // one per complete left stance in the analysed part
  double toe_off_fx_max = kNaN, toe_off_fz_max = kNaN;
  // Sum over actuated joints of the integral of max(tau qd, 0) dt over the
  // analysed part (trapezoid rule), J; and that per metre of distance.
  double positive_work = 0.0;
  double energy_per_metre = kNaN;  // J/m; NaN when the distance is under 1 cm
  // Mechanical cost of transport: positive work / (body weight * distance).
  double cost_of_transport = kNaN;
  StanceSummary stance;  // gait-lab numbers of both feet's clean stances
  // N m/rad: the toe spring, -tau/theta of the toe joints by least squares
  // over the log; NaN without toes (or toes that never moved).
  double toe_stiffness = kNaN;
};

WalkMetrics compute_metrics(const WalkSeries& w, const MetricOptions& options = {});

}  // namespace hallux::walk_report
