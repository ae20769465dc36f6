#include "hallux/walk_report/walk_metrics.hpp"

#include <algorithm>

#include "grf/filter.hpp"

namespace hallux::walk_report {
namespace {

// First event of the given edge at or after sample `from`, as a sample index;
// `fallback` if there is none.
std::size_t next_edge(const std::vector<ContactEvent>& events, ContactEdge edge, std::size_t from,
                      std::size_t fallback) {
  for (const ContactEvent& e : events)
    if (e.edge == edge && e.index >= from) return e.index;
  return fallback;
}

void mean_and_max(const std::vector<double>& v, double& mean, double& max) {
  if (v.empty()) return;
  double sum = 0.0;
  max = v.front();
  for (double x : v) {
    sum += x;
    max = std::max(max, x);
  }
  mean = sum / static_cast<double>(v.size());
}

}  // namespace

WalkMetrics compute_metrics(const WalkSeries& w, const MetricOptions& options) {
  const std::vector<Sample>& s = w.samples;
  WalkMetrics m;
  m.window = walking_window(w);
  m.outcome = run_outcome(w, m.window);
  m.left_events = contact_events(w, 0, options.contact_hold);
  m.right_events = contact_events(w, 1, options.contact_hold);
  m.left_knee_transitions = knee_transitions(w, 0);

  m.analysed_end = s.size();
  if (m.outcome.kind != Outcome::Completed && m.window.has_touchdown) {
    // Keep the double support after the last touchdown, stop where the step
    // that did not finish begins.
    std::size_t i = m.window.last_touchdown + 1;
    while (i < s.size() && !(s[i].has_plan && (s[i].support == 1 || s[i].support == 2))) ++i;
    m.analysed_end = i < s.size() ? i : m.window.last_touchdown + 1;
  }
  const std::size_t end = m.analysed_end;
  m.t_analysed_end = s[end - 1].t;
  m.distance = s[end - 1].com[0] - s.front().com[0];

  const std::size_t w0 = std::min(m.window.samples.begin, end - 1);
  const std::size_t w1 = std::max(std::min(m.window.samples.end, end), w0 + 1);
  m.t_window_begin = s[w0].t;
  m.t_window_end = s[w1 - 1].t;
  double z_sum = 0.0;
  m.com_z_min = m.com_z_max = s[w0].com[2];
  for (std::size_t i = w0; i < w1; ++i) {
    z_sum += s[i].com[2];
    m.com_z_min = std::min(m.com_z_min, s[i].com[2]);
    m.com_z_max = std::max(m.com_z_max, s[i].com[2]);
  }
  m.com_z_mean = z_sum / static_cast<double>(w1 - w0);
  m.com_z_range = m.com_z_max - m.com_z_min;

  std::vector<double> peaks;
  for (const ContactEvent& e : m.left_events) {
    if (e.edge != ContactEdge::HeelStrike || e.index >= end) continue;
    const std::size_t right_off = next_edge(m.right_events, ContactEdge::ToeOff, e.index, end);
    const std::size_t left_off = next_edge(m.left_events, ContactEdge::ToeOff, e.index, end);
    const std::size_t stop = std::min({right_off, left_off, end});
    KneePeak p;
    p.t_strike = e.t;
    p.closed = right_off == stop && right_off < end;
    std::size_t best = e.index;
    for (std::size_t i = e.index; i < std::max(stop, e.index + 1); ++i)
      if (s[i].knee[0] > s[best].knee[0]) best = i;
    p.t = s[best].t;
    p.angle = s[best].knee[0];
    m.knee_peaks.push_back(p);
    peaks.push_back(p.angle);
  }
  mean_and_max(peaks, m.knee_peak_mean, m.knee_peak_max);

  // Toe-off force on the 20 Hz zero-lag low-passed force, like the gait
  // lab's characteristic points (raw peaks are in the stance numbers).
  std::vector<double> fx_raw, fz_raw;
  for (const Sample& a : s) fx_raw.push_back(a.grf_x[0]), fz_raw.push_back(a.grf_z[0]);
  const double hz = s.size() > 1 ? static_cast<double>(s.size() - 1) / (s.back().t - s.front().t) : 1000.0;
  const std::vector<double> fx_f = grf::lowpass_zero_lag(fx_raw, hz, 20.0);
  const std::vector<double> fz_f = grf::lowpass_zero_lag(fz_raw, hz, 20.0);
  for (const Interval& stance : complete_stances(m.left_events)) {
    if (stance.end > end) continue;
    ToeOffGrf g;
    g.t_strike = s[stance.begin].t;
    g.t_toe_off = s[stance.end].t;  // the first sample off the ground
    const double t_from = g.t_toe_off - options.toe_off_fraction * (g.t_toe_off - g.t_strike);
    bool any = false;
    for (std::size_t i = stance.begin; i < stance.end; ++i) {
      if (s[i].t < t_from) continue;
      g.fx = any ? std::max(g.fx, fx_f[i]) : fx_f[i];
      g.fz = any ? std::max(g.fz, fz_f[i]) : fz_f[i];
      any = true;
    }
    if (!any) continue;  // a stance of a sample or two (only with --contact-hold 0)
    m.toe_off.push_back(g);
    m.toe_off_fx_max = std::isnan(m.toe_off_fx_max) ? g.fx : std::max(m.toe_off_fx_max, g.fx);
    m.toe_off_fz_max = std::isnan(m.toe_off_fz_max) ? g.fz : std::max(m.toe_off_fz_max, g.fz);
  }

  for (std::size_t i = 1; i < end; ++i)
    m.positive_work += 0.5 * (s[i - 1].positive_power + s[i].positive_power) * (s[i].t - s[i - 1].t);
  if (m.distance >= 0.01) m.energy_per_metre = m.positive_work / m.distance;

  m.stance = stance_summary(w, end, options.stance);
  if (m.distance >= 0.01 && m.stance.body_weight_n > 0)
    m.cost_of_transport = m.positive_work / (m.stance.body_weight_n * m.distance);

  // The spring the run had, from its own log: least squares of tau = -k theta
  // over both toes (the damper's share averages out over the oscillations).
  if (w.has_toes) {
    double tau_theta = 0.0, theta2 = 0.0;
    for (const Sample& a : s)
      for (int side = 0; side < 2; ++side)
        if (!std::isnan(a.toe[side]) && !std::isnan(a.toe_tau[side])) {
          tau_theta += a.toe_tau[side] * a.toe[side];
          theta2 += a.toe[side] * a.toe[side];
        }
    if (theta2 > 1e-9) m.toe_stiffness = -tau_theta / theta2;
  }
  return m;
}

}  // namespace hallux::walk_report
