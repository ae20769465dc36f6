#include "grf/force_stances.hpp"

#include "grf/filter.hpp"
#include "grf/resample.hpp"

namespace hallux::grf {

std::vector<ForceStance> stances_from_forces(const std::vector<double>& t, const std::vector<double>& fz,
                                             const std::vector<double>& fx, double body_weight_n,
                                             const ForceStanceOptions& o) {
  std::vector<ForceStance> out;
  if (t.size() < 3 || fz.size() != t.size() || fx.size() != t.size()) return out;
  const double hz = static_cast<double>(t.size() - 1) / (t.back() - t.front());
  const std::vector<double> fz_f = lowpass_zero_lag(fz, hz, o.lowpass_hz);
  const std::vector<double> fx_f = lowpass_zero_lag(fx, hz, o.lowpass_hz);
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
  // Threshold crossings interpolated between samples, as for the human files.
  auto cross = [&](std::size_t a, std::size_t b) {
    const double df = fz[b] - fz[a];
    return df == 0 ? t[a] : t[a] + (o.threshold_n - fz[a]) / df * (t[b] - t[a]);
  };
  for (const Run& run : runs) {
    if (run.first == 0 || run.last + 1 >= fz.size()) continue;
    const double t_on = cross(run.first - 1, run.first), t_off = cross(run.last, run.last + 1);
    if (t_off - t_on < o.min_duration_s || t_on < o.t_from || t_off > o.t_to) continue;
    ForceStance s;
    s.first = run.first;
    s.last = run.last;
    s.profile.file = "simulation";
    s.profile.t_on = t_on;
    s.profile.t_off = t_off;
    s.profile.body_weight_n = body_weight_n;
    s.profile.vertical = resample_linear(t, fz_f, t_on, t_off, o.samples);
    s.profile.fore_aft = resample_linear(t, fx_f, t_on, t_off, o.samples);
    for (double& v : s.profile.vertical) v /= body_weight_n;
    for (double& v : s.profile.fore_aft) v /= body_weight_n;
    s.filtered_vertical_n.assign(fz_f.begin() + static_cast<long>(run.first),
                                 fz_f.begin() + static_cast<long>(run.last) + 1);
    s.filtered_fore_aft_n.assign(fx_f.begin() + static_cast<long>(run.first),
                                 fx_f.begin() + static_cast<long>(run.last) + 1);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace hallux::grf
