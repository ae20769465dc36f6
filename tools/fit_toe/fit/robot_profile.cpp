#include "fit/robot_profile.hpp"

#include "grf/filter.hpp"
#include "grf/resample.hpp"
#include "grf/stance.hpp"

#include <cstddef>

namespace hallux::fit_toe {

std::vector<grf::Stance> robot_stances(const std::vector<walk::TickRecord>& records, int side,
                                       double body_weight_n, const RobotStanceOptions& o) {
  std::vector<grf::Stance> out;
  if (records.size() < 3) return out;
  std::vector<double> t, fz, fx;
  t.reserve(records.size());
  for (const walk::TickRecord& r : records) {
    const Eigen::Vector3d f = r.grf(side);
    t.push_back(r.t);
    fx.push_back(f.x());
    fz.push_back(f.z());
  }
  const double hz = (records.size() - 1) / (t.back() - t.front());
  const std::vector<double> fz_f = grf::lowpass_zero_lag(fz, hz, o.lowpass_hz);
  const std::vector<double> fx_f = grf::lowpass_zero_lag(fx, hz, o.lowpass_hz);
  // Runs of raw force above the threshold, joined across short gaps.
  struct Run {
    std::size_t first, last;
  };
  std::vector<Run> runs;
  for (std::size_t i = 0; i < fz.size(); ++i) {
    if (fz[i] <= o.threshold_n) continue;
    if (!runs.empty() && t[i] - t[runs.back().last] <= o.max_gap_s + 1e-9)
      runs.back().last = i;
    else
      runs.push_back({i, i});
  }
  for (const Run& run : runs) {
    if (run.first == 0 || run.last + 1 >= fz.size()) continue;  // cut by the records' ends
    // Threshold crossings interpolated between samples, as hallux_grf does.
    auto cross = [&](std::size_t a, std::size_t b) {
      const double df = fz[b] - fz[a];
      return df == 0 ? t[a] : t[a] + (o.threshold_n - fz[a]) / df * (t[b] - t[a]);
    };
    const double t_on = cross(run.first - 1, run.first), t_off = cross(run.last, run.last + 1);
    if (t_off - t_on < o.min_duration_s || t_on < o.t_from || t_off > o.t_to) continue;
    const grf::StanceWindow w{run.first, run.last, t_on, t_off};
    grf::Stance s;
    s.file = "simulation";
    s.channel = side == 0 ? "left" : "right";
    s.foot = side == 0 ? grf::Foot::left : grf::Foot::right;
    s.t_on = w.t_on;
    s.t_off = w.t_off;
    s.body_weight_n = body_weight_n;
    s.vertical = grf::resample_linear(t, fz_f, w.t_on, w.t_off, o.samples);
    s.fore_aft = grf::resample_linear(t, fx_f, w.t_on, w.t_off, o.samples);
    for (double& v : s.vertical) v /= body_weight_n;
    for (double& v : s.fore_aft) v /= body_weight_n;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace hallux::fit_toe
