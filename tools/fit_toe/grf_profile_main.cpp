// hallux-grf-profile: look at what hallux_grf makes of human GRF files before
// a fit uses them: the stances found, their characteristic points, and the
// averaged profile as CSV + PNG.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "grf/characteristics.hpp"
#include "grf/error.hpp"
#include "grf/load.hpp"
#include "grf/reference.hpp"
#include "grf/resample.hpp"
#include "grf_csv_out.hpp"
#include "grf_plot.hpp"
#include "hallux/cli/number_checks.hpp"

namespace grf = hallux::grf;
namespace cli = hallux::cli;

namespace {

grf::Characteristics of(const grf::Stance& s) {
  return grf::characteristics(grf::percent_grid(s.vertical.size()), s.vertical, s.fore_aft);
}

void print_stance(const grf::Stance& s, const grf::Characteristics& c) {
  std::printf(
      "  %-11s %-6s %6.3f-%6.3f s %5.3f s | F1 %4.2f@%2.0f%% valley %4.2f@%2.0f%% F2 %4.2f@%2.0f%% | "
      "brake %6.3f@%2.0f%% prop %5.3f@%2.0f%% cross %2.0f%%\n",
      s.channel.c_str(), grf::to_string(s.foot), s.t_on, s.t_off, s.duration(), c.f1.value, c.f1.percent,
      c.valley.value, c.valley.percent, c.f2.value, c.f2.percent, c.braking.value, c.braking.percent,
      c.propulsive.value, c.propulsive.percent, c.crossover_percent);
}

struct MeanSd {
  double mean = 0, sd = 0;
};

template <class Get>
MeanSd stat(const std::vector<grf::Characteristics>& cs, Get get) {
  MeanSd m;
  for (const auto& c : cs) m.mean += get(c);
  m.mean /= static_cast<double>(cs.size());
  for (const auto& c : cs) m.sd += std::pow(get(c) - m.mean, 2);
  m.sd = cs.size() > 1 ? std::sqrt(m.sd / static_cast<double>(cs.size() - 1)) : 0;
  return m;
}

void print_summary(const std::vector<grf::Characteristics>& cs, const grf::Profile& p) {
  auto line = [&](const char* name, auto value, auto pct) {
    const MeanSd v = stat(cs, value), t = stat(cs, pct);
    std::printf("  %-16s %6.3f +- %5.3f BW  @ %4.1f +- %3.1f %% stance\n", name, v.mean, v.sd, t.mean, t.sd);
  };
  std::printf("\nper-stance characteristic values (mean +- SD over %zu stances):\n", cs.size());
  std::printf("  %-16s %6.3f +- %5.3f s\n", "stance time", p.stance_s_mean, p.stance_s_sd);
  line(
      "F1", [](auto& c) { return c.f1.value; }, [](auto& c) { return c.f1.percent; });
  line(
      "valley", [](auto& c) { return c.valley.value; }, [](auto& c) { return c.valley.percent; });
  line(
      "F2", [](auto& c) { return c.f2.value; }, [](auto& c) { return c.f2.percent; });
  line(
      "peak braking", [](auto& c) { return c.braking.value; }, [](auto& c) { return c.braking.percent; });
  line(
      "peak propulsive", [](auto& c) { return c.propulsive.value; }, [](auto& c) { return c.propulsive.percent; });
  const MeanSd x = stat(cs, [](auto& c) { return c.crossover_percent; });
  std::printf("  %-16s %4.1f +- %3.1f %% stance\n", "crossover", x.mean, x.sd);

  const auto a = grf::characteristics(p.percent, p.vertical_mean, p.fore_aft_mean);
  std::printf(
      "\naveraged profile: F1 %.3f@%.0f%%  valley %.3f@%.0f%%  F2 %.3f@%.0f%%  "
      "braking %.3f@%.0f%%  propulsive %.3f@%.0f%%  crossover %.0f%%\n",
      a.f1.value, a.f1.percent, a.valley.value, a.valley.percent, a.f2.value, a.f2.percent, a.braking.value,
      a.braking.percent, a.propulsive.value, a.propulsive.percent, a.crossover_percent);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Reads human ground-reaction-force files (OpenSim .mot or CSV), finds the stances of the\n"
      "chosen foot, normalises them by body weight and stance duration, prints their\n"
      "characteristic points and writes the averaged profile as CSV and PNG (gnuplot).\n"
      "Body mass: --body-mass, else a `body_mass_kg=` header line, else the documented value\n"
      "for the trials of docs/human-grf.md.",
      "hallux-grf-profile"};
  std::vector<std::string> files;
  grf::GrfOptions opt;
  std::string foot = "both", fore_aft = "plus-x", up, plate_feet;
  std::optional<double> mass;
  std::string time_col, fa_col, vert_col, lat_col;
  std::string csv = "grf_profile.csv", png = "grf_profile.png";
  bool no_plot = false, with_reference = false;

  app.add_option("files", files, "GRF files (.mot/.sto/.csv)")->required();
  app.add_option("--foot", foot, "left, right or both")->capture_default_str();
  app.add_option("--body-mass", mass, "body mass in kg, for every file given")->check(cli::Positive);
  app.add_option("--threshold", opt.stance.threshold_n, "contact threshold, N")
      ->capture_default_str()
      ->check(cli::Positive);
  app.add_option("--min-duration", opt.stance.min_duration_s, "shortest stance, s")
      ->capture_default_str()
      ->check(cli::Positive);
  app.add_option("--max-duration", opt.stance.max_duration_s, "longest stance, s")
      ->capture_default_str()
      ->check(cli::Positive);
  app.add_option("--lowpass", opt.lowpass_hz, "zero-lag low-pass cutoff, Hz (0 = raw)")
      ->capture_default_str()
      ->check(cli::NonNegative);
  app.add_option("--samples", opt.samples, "grid points over 0-100 % stance")
      ->capture_default_str()
      ->check(cli::WholeInRange(3, 100000));
  app.add_option("--force-scale", opt.force_scale, "multiplier from the file's force unit to N")
      ->capture_default_str()
      ->check(cli::Positive);
  app.add_option("--fore-aft", fore_aft, "walking direction: plus-x, minus-x or braking-first")->capture_default_str();
  app.add_option("--time-col", time_col, "name of the time column (default: time)");
  app.add_option("--fore-aft-col", fa_col, "fore-aft force column (a single custom channel)");
  app.add_option("--vertical-col", vert_col, "vertical force column (a single custom channel)");
  app.add_option("--lateral-col", lat_col, "lateral force column (a single custom channel)");
  app.add_option("--up", up, "the file's up axis: y (OpenSim) or z (hallux)");
  app.add_option("--plate-feet", plate_feet, "feet on force plates 1,2,...: e.g. left,right");
  app.add_option("--csv", csv, "averaged profile CSV to write")->capture_default_str();
  app.add_option("--png", png, "plot to write")->capture_default_str();
  app.add_flag("--no-plot", no_plot, "write no PNG");
  app.add_flag("--reference", with_reference, "add the built-in normal-walking reference to CSV and plot");
  HALLUX_CLI_PARSE(app, argc, argv);

  try {
    opt.foot = grf::parse_foot(foot, "--foot");
    opt.body_mass_kg = mass;
    if (fore_aft == "plus-x")
      opt.fore_aft = grf::ForeAftSign::plus_x;
    else if (fore_aft == "minus-x")
      opt.fore_aft = grf::ForeAftSign::minus_x;
    else if (fore_aft == "braking-first")
      opt.fore_aft = grf::ForeAftSign::braking_first;
    else
      throw grf::GrfError("--fore-aft is '" + fore_aft + "'; use plus-x, minus-x or braking-first.");
    if (up == "y")
      opt.columns.up = grf::UpAxis::y;
    else if (up == "z")
      opt.columns.up = grf::UpAxis::z;
    else if (!up.empty())
      throw grf::GrfError("--up is '" + up + "'; use y or z.");
    if (!time_col.empty()) opt.columns.time = time_col;
    if (!fa_col.empty()) opt.columns.fore_aft = fa_col;
    if (!vert_col.empty()) opt.columns.vertical = vert_col;
    if (!lat_col.empty()) opt.columns.lateral = lat_col;
    for (std::size_t b = 0; b < plate_feet.size();) {
      const auto e = std::min(plate_feet.find(',', b), plate_feet.size());
      opt.plate_feet.push_back(grf::parse_foot(plate_feet.substr(b, e - b), "--plate-feet entry"));
      b = e + 1;
    }

    std::vector<grf::Stance> all;
    std::vector<grf::Characteristics> cs;
    for (const auto& f : files) {
      const auto trial = grf::load_grf(f, opt);
      std::printf("%s: layout %s, %.0f Hz, body mass %.2f kg (%s), %zu stance(s)\n", f.c_str(), trial.layout.c_str(),
                  trial.sample_hz, trial.body_mass_kg, trial.mass_source.c_str(), trial.stances.size());
      for (const auto& s : trial.stances) {
        cs.push_back(of(s));
        print_stance(s, cs.back());
        all.push_back(s);
      }
    }
    const auto profile = grf::average(all);
    print_summary(cs, profile);

    std::optional<grf::Profile> ref;
    if (with_reference) ref = grf::reference_normal_walking(opt.samples);
    if (!hallux::fit_toe::write_profile_csv(csv, profile, ref))
      throw grf::GrfError("cannot write the profile CSV '" + csv + "'; check the folder exists and is writable.");
    std::printf("\nwrote %s\n", csv.c_str());
    if (!no_plot) {
      if (!hallux::fit_toe::gnuplot_available()) {
        std::fprintf(stderr,
                     "gnuplot not found on PATH, so no PNG was written (install it with "
                     "`apt-get install -y gnuplot-nox`); the CSV is complete.\n");
      } else {
        const std::string title =
            std::to_string(profile.n_stances) + " stances from " + std::to_string(files.size()) + " file(s)";
        const std::string err = hallux::fit_toe::plot_profile_png(png, profile, ref, title);
        if (!err.empty()) throw grf::GrfError("plotting " + png + " failed: " + err + ".");
        std::printf("wrote %s\n", png.c_str());
      }
    }
  } catch (const grf::GrfError& e) {
    std::fprintf(stderr, "hallux-grf-profile: %s\n", e.what());
    return 1;
  }
  return 0;
}
