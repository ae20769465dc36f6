#include "hallux/walk_report/stance_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "grf/force_stances.hpp"
#include "grf/human_band.hpp"
#include "grf/resample.hpp"

namespace hallux::walk_report {
namespace {

// The standing start carries the whole weight on both feet: its mean ground
// force is the body weight (the "BW from GRF" check of gait labs).
double weight_from_standing(const WalkSeries& w, std::string& source) {
  double sum = 0.0;
  int n = 0;
  for (const Sample& s : w.samples) {
    if (s.t < 0.3) continue;
    if (s.has_plan && s.support != 3) break;  // the walk has begun
    if (s.t > 1.0) break;
    sum += s.grf_z[0] + s.grf_z[1];
    ++n;
  }
  if (n >= 100) {
    source = "mean ground force of the standing start";
    return sum / n;
  }
  for (const Sample& s : w.samples) sum += s.grf_z[0] + s.grf_z[1];
  source = "mean ground force of the whole log";
  return sum / static_cast<double>(w.samples.size());
}

void fill_raw_numbers(const WalkSeries& w, const grf::ForceStance& fs, double bw, const StanceOptions& o,
                      StanceMetrics& m) {
  const std::vector<Sample>& s = w.samples;
  const double duration = m.t_off - m.t_on;
  for (std::size_t i = fs.first; i <= fs.last; ++i) {
    const double f = s[i].grf_z[m.side] / bw, pct = 100.0 * (s[i].t - m.t_on) / duration;
    if (f > m.raw_peak_bw) m.raw_peak_bw = f, m.raw_peak_percent = pct;
    if (pct <= 100.0 * o.transient_fraction)
      m.transient_bw = std::max(m.transient_bw, (s[i].grf_z[m.side] - fs.filtered_vertical_n[i - fs.first]) / bw);
    if (s[i].t >= m.t_off - o.liftoff_window_s) m.liftoff_load_bw = std::max(m.liftoff_load_bw, f);
    const double fx = fs.filtered_fore_aft_n[i - fs.first] / bw;
    const double dt = i > fs.first ? s[i].t - s[i - 1].t : 0.0;
    (fx < 0 ? m.braking_impulse : m.propulsive_impulse) += fx * dt;
  }
  // CoP at 10 % and 90 % of stance: the nearest samples that have one.
  auto cop_at = [&](double pct) {
    const double t = m.t_on + pct / 100.0 * duration;
    double best = kNaN, dist = 1e9;
    for (std::size_t i = fs.first; i <= fs.last; ++i)
      if (!std::isnan(s[i].cop_x[m.side]) && std::abs(s[i].t - t) < dist)
        best = s[i].cop_x[m.side], dist = std::abs(s[i].t - t);
    return best;
  };
  m.cop_travel_m = cop_at(90.0) - cop_at(10.0);
}

double rms(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

void summarise(const std::vector<Sample>& s, std::size_t end, const StanceOptions& o, StanceSummary& out) {
  if (out.stances.empty()) return;
  std::vector<grf::Stance> profiles;
  for (const StanceMetrics& m : out.stances) profiles.push_back(m.profile);
  out.mean = grf::average(profiles);
  out.mean_points = grf::characteristics(out.mean.percent, out.mean.vertical_mean, out.mean.fore_aft_mean);
  const grf::Profile human = grf::human_band();
  out.rms_vertical_bw = rms(out.mean.vertical_mean, human.vertical_mean);
  out.rms_fore_aft_bw = rms(out.mean.fore_aft_mean, human.fore_aft_mean);
  out.max_raw_bw = 0.0;
  for (std::size_t i = 0; i < end; ++i)
    if (s[i].t >= o.skip_s)
      out.max_raw_bw = std::max(out.max_raw_bw, std::max(s[i].grf_z[0], s[i].grf_z[1]) / out.body_weight_n);
  out.max_liftoff_load_bw = out.min_f2_bw = out.min_propulsive_bw = out.max_braking_bw = kNaN;
  for (const StanceMetrics& m : out.stances) {
    auto keep = [](double& acc, double v, bool larger) {
      if (std::isnan(acc) || (larger ? v > acc : v < acc)) acc = v;
    };
    keep(out.max_liftoff_load_bw, m.liftoff_load_bw, true);
    keep(out.min_f2_bw, m.points.f2.value, false);
    keep(out.min_propulsive_bw, m.points.propulsive.value, false);
    keep(out.max_braking_bw, m.points.braking.value, true);
  }
}

}  // namespace

StanceSummary stance_summary(const WalkSeries& w, std::size_t end, const StanceOptions& o) {
  StanceSummary out;
  if (o.body_mass_kg > 0) {
    out.body_weight_n = o.body_mass_kg * grf::kGravity;
    out.body_weight_source = "--body-mass";
  } else {
    out.body_weight_n = weight_from_standing(w, out.body_weight_source);
  }
  end = std::min(end, w.samples.size());
  if (end < 3 || !(out.body_weight_n > 0)) return out;
  std::vector<double> t, fz, fx;
  for (std::size_t i = 0; i < end; ++i) t.push_back(w.samples[i].t);
  for (int side = 0; side < 2; ++side) {
    fz.clear();
    fx.clear();
    for (std::size_t i = 0; i < end; ++i) {
      fz.push_back(w.samples[i].grf_z[side]);
      fx.push_back(w.samples[i].grf_x[side]);
    }
    grf::ForceStanceOptions fo;
    fo.t_from = o.skip_s;  // the stance the robot starts in is no step
    for (const grf::ForceStance& fs : grf::stances_from_forces(t, fz, fx, out.body_weight_n, fo)) {
      StanceMetrics m;
      m.side = side;
      m.t_on = fs.profile.t_on;
      m.t_off = fs.profile.t_off;
      m.profile = fs.profile;
      m.points =
          grf::characteristics(grf::percent_grid(m.profile.vertical.size()), m.profile.vertical, m.profile.fore_aft);
      fill_raw_numbers(w, fs, out.body_weight_n, o, m);
      out.stances.push_back(m);
    }
  }
  std::sort(out.stances.begin(), out.stances.end(),
            [](const StanceMetrics& a, const StanceMetrics& b) { return a.t_on < b.t_on; });
  summarise(w.samples, end, o, out);
  return out;
}

}  // namespace hallux::walk_report
