#include "grf/load.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>

#include "grf/error.hpp"
#include "grf/filter.hpp"
#include "grf/frame.hpp"
#include "grf/known_trials.hpp"
#include "grf/resample.hpp"
#include "grf/table.hpp"

namespace hallux::grf {
namespace {

std::string num(double v, const char* fmt = "%.3g") {
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

// Plausible per-foot peak vertical force in walking and running, BW.  Outside
// it the unit (kN, N/kg, lbf) or the body mass is wrong, not the gait.
constexpr double kMinPeakBw = 0.5, kMaxPeakBw = 4.0;

void determine_mass(const std::string& path, const Table& t, const GrfOptions& opt,
                    const std::optional<KnownTrial>& known, GrfTrial& out) {
  if (opt.body_mass_kg) {
    out.body_mass_kg = *opt.body_mass_kg;
    out.mass_source = "option";
  } else if (auto m = header_body_mass(t.header)) {
    out.body_mass_kg = *m;
    out.mass_source = "file header";
  } else if (known) {
    out.body_mass_kg = known->body_mass_kg;
    out.mass_source = known->mass_source;
  } else {
    throw GrfError("cannot determine the body mass for GRF file '" + path +
                   "': its header states none and it is not a documented trial; give it with "
                   "--body-mass KG (GrfOptions::body_mass_kg).");
  }
  if (!(out.body_mass_kg > 0 && out.body_mass_kg < 500))
    throw GrfError("body mass " + num(out.body_mass_kg) + " kg for GRF file '" + path + "' (" + out.mass_source +
                   ") is not a plausible human mass; give it in kg with --body-mass.");
}

std::vector<Channel> select_channels(const std::string& path, const Layout& l, Foot foot) {
  if (foot == Foot::both) return l.channels;
  std::vector<Channel> out;
  std::string unknown, labels;
  for (const auto& c : l.channels) {
    labels += (labels.empty() ? "" : ", ") + c.label;
    if (c.foot == foot) out.push_back(c);
    if (c.foot == Foot::unknown) unknown += (unknown.empty() ? "" : ", ") + c.label;
  }
  if (!unknown.empty())
    throw GrfError("GRF file '" + path + "' does not say which foot is on " + unknown +
                   "; map them with --plate-feet (e.g. left,right) or use --foot both.");
  if (out.empty())
    throw GrfError("GRF file '" + path + "' has no " + to_string(foot) + "-foot channel (it has: " + labels +
                   "); pick another --foot.");
  return out;
}

const std::vector<double>& column(const Table& t, const std::string& name) {
  return t.columns[static_cast<std::size_t>(t.find(name))];
}

void check_time(const std::string& path, const std::vector<double>& time, const std::string& name) {
  if (time.size() < 3)
    throw GrfError("GRF file '" + path + "' has only " + std::to_string(time.size()) +
                   " data rows; a stance needs a recording of at least a few samples.");
  for (std::size_t i = 1; i < time.size(); ++i)
    if (!(time[i] > time[i - 1]))
      throw GrfError("GRF file '" + path + "' column '" + name + "' does not increase at data row " +
                     std::to_string(i + 1) + " (" + num(time[i - 1]) + " then " + num(time[i]) +
                     " s); sort the rows or name the time column with --time-col.");
}

// Upside-down vertical axes show as large negative "contact" forces.
void check_vertical_sign(const std::string& path, const std::vector<double>& vz, const std::string& name) {
  const auto [lo, hi] = std::minmax_element(vz.begin(), vz.end());
  if (-*lo > 100.0 && -*lo > *hi)
    throw GrfError("vertical force in column '" + name + "' of GRF file '" + path + "' is mostly negative (min " +
                   num(*lo) + " N, max " + num(*hi) +
                   " N), so the up axis is wrong; check --up (OpenSim is y up) and --vertical-col.");
}

}  // namespace

std::optional<double> header_body_mass(const std::vector<std::string>& header) {
  static const std::regex re(R"(^\s*#?\s*(?:body_?)?mass(?:_kg)?\s*[=:]\s*([-+0-9.eE]+)\s*(?:kg)?\s*$)",
                             std::regex::icase);
  for (const auto& line : header) {
    std::smatch m;
    if (std::regex_match(line, m, re)) return std::stod(m[1]);
  }
  return std::nullopt;
}

GrfTrial load_grf(const std::string& path, const GrfOptions& opt) {
  const Table t = read_table(path);
  const auto known = find_known_trial(path);
  const std::vector<Foot> plate_feet =
      !opt.plate_feet.empty() ? opt.plate_feet : (known ? known->plate_feet : std::vector<Foot>{});
  const Layout layout = detect_layout(t, opt.columns, opt.foot, plate_feet);

  GrfTrial out;
  out.path = path;
  out.layout = layout.name;
  determine_mass(path, t, opt, known, out);
  const double bw = out.body_mass_kg * kGravity;

  const auto& time = column(t, layout.time);
  check_time(path, time, layout.time);
  out.sample_hz = static_cast<double>(time.size() - 1) / (time.back() - time.front());

  const auto channels = select_channels(path, layout, opt.foot);
  std::string labels;
  double max_seen = 0;
  std::size_t partial = 0, wrong_length = 0;
  for (const auto& ch : channels) {
    labels += (labels.empty() ? "" : ", ") + ch.label;
    // Into the hallux frame and newtons before anything else looks at them.
    const auto& cx = column(t, ch.fore_aft);
    const auto& cv = column(t, ch.vertical);
    const auto& cl = column(t, ch.lateral);
    std::vector<double> fx(time.size()), fz(time.size());
    for (std::size_t i = 0; i < time.size(); ++i) {
      const Force f = to_hallux_frame(cx[i], cv[i], cl[i], layout.up);
      fx[i] = f.x * opt.force_scale;
      fz[i] = f.z * opt.force_scale;
    }
    check_vertical_sign(path, fz, ch.vertical);

    // Contact is decided on the raw force (documented method); the peaks are
    // read from the filtered one, since raw heel-strike transients are
    // sharper than F1 and would be picked instead.
    const StanceSearch found = find_stances(time, fz, opt.stance);
    max_seen = std::max(max_seen, found.max_force_n);
    partial += found.partial;
    wrong_length += found.out_of_range;
    const auto fz_f = lowpass_zero_lag(fz, out.sample_hz, opt.lowpass_hz);
    const auto fx_f = lowpass_zero_lag(fx, out.sample_hz, opt.lowpass_hz);
    for (const auto& w : found.stances) {
      Stance s;
      s.file = path;
      s.channel = ch.label;
      s.foot = ch.foot;
      s.t_on = w.t_on;
      s.t_off = w.t_off;
      s.body_weight_n = bw;
      s.vertical = resample_linear(time, fz_f, w.t_on, w.t_off, opt.samples);
      s.fore_aft = resample_linear(time, fx_f, w.t_on, w.t_off, opt.samples);
      for (double& v : s.vertical) v /= bw;
      for (double& v : s.fore_aft) v /= bw;

      const double peak = *std::max_element(s.vertical.begin(), s.vertical.end());
      if (peak < kMinPeakBw || peak > kMaxPeakBw)
        throw GrfError("stance " + num(w.t_on, "%.3f") + "-" + num(w.t_off, "%.3f") + " s on " + ch.label +
                       " of GRF file '" + path + "' peaks at " + num(peak) + " BW (BW " + num(bw, "%.1f") + " N from " +
                       num(out.body_mass_kg) +
                       " kg), so forces are not in N or the mass is wrong; fix --force-scale or --body-mass.");

      bool flip = opt.fore_aft == ForeAftSign::minus_x;
      if (opt.fore_aft == ForeAftSign::braking_first) {
        double early = 0;
        for (std::size_t i = 0; i < s.fore_aft.size() && 100.0 * i <= 30.0 * (s.fore_aft.size() - 1); ++i)
          early += s.fore_aft[i];
        flip = early > 0;
      }
      if (flip)
        for (double& v : s.fore_aft) v = -v;
      s.fore_aft_flipped = flip;
      out.stances.push_back(std::move(s));
    }
  }
  if (out.stances.empty())
    throw GrfError("no stance found in GRF file '" + path + "' on " + labels + ": vertical force never stayed above " +
                   num(opt.stance.threshold_n) + " N for " + num(opt.stance.min_duration_s) + "-" +
                   num(opt.stance.max_duration_s) + " s inside the recording (max seen " + num(max_seen, "%.1f") +
                   " N; " + std::to_string(partial) + " runs cut by the file edges, " + std::to_string(wrong_length) +
                   " of wrong length); check --vertical-col, lower --threshold/--min-duration" +
                   (max_seen <= opt.stance.threshold_n ? ", or fix the unit with --force-scale (kN: 1000)." : "."));
  return out;
}

}  // namespace hallux::grf
