#include "grf_plot.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace hallux::fit_toe {

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

namespace {

// Inline datablock, so no temporary data file has to be cleaned up.
std::string datablock(const grf::Profile& p, const std::optional<grf::Profile>& ref) {
  std::ostringstream s;
  s << "$data << EOD\n";
  for (std::size_t i = 0; i < p.percent.size(); ++i) {
    s << p.percent[i] << ' ' << p.vertical_mean[i] << ' ' << p.vertical_sd[i] << ' ' << p.fore_aft_mean[i] << ' '
      << p.fore_aft_sd[i];
    if (ref && i < ref->percent.size()) s << ' ' << ref->vertical_mean[i] << ' ' << ref->fore_aft_mean[i];
    s << '\n';
  }
  s << "EOD\n";
  return s.str();
}

// gnuplot strings are single-quoted; a quote inside is doubled.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string plot_profile_png(const std::string& png, const grf::Profile& p, const std::optional<grf::Profile>& ref,
                             const std::string& title) {
  std::ostringstream g;
  g << datablock(p, ref);
  g << "set terminal pngcairo size 900,900 font 'sans,11'\n"
    << "set output " << quoted(png) << "\n"
    << "set multiplot layout 2,1 title " << quoted(title) << "\n"
    << "set grid\nset xrange [0:100]\nset key top right\n"
    << "set style fill transparent solid 0.25 noborder\n"
    << "set ylabel 'vertical GRF [BW]'\nset yrange [0:*]\n";
  const std::string ref_v =
      ref ? ", $data using 1:6 with lines lw 2 dt 2 lc rgb '#444444' title 'reference (docs/human-grf.md, 1.0-1.5 m/s)'"
          : "";
  const std::string ref_x = ref ? ", $data using 1:7 with lines lw 2 dt 2 lc rgb '#444444' title 'reference'" : "";
  g << "plot $data using 1:($2-$3):($2+$3) with filledcurves lc rgb '#1f77b4' title 'mean +- SD', "
    << "$data using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'mean (n=" << p.n_stances << ")'" << ref_v << "\n";
  g << "set xlabel 'stance [%]'\nset ylabel 'fore-aft GRF [BW]  (- braking, + propulsive)'\n"
    << "set yrange [*:*]\nset xzeroaxis lt -1\n"
    << "plot $data using 1:($4-$5):($4+$5) with filledcurves lc rgb '#d62728' title 'mean +- SD', "
    << "$data using 1:4 with lines lw 2 lc rgb '#d62728' title 'mean'" << ref_x << "\n"
    << "unset multiplot\nset output\n";

  FILE* pipe = popen("gnuplot 2>&1", "w");
  if (!pipe) return "could not start gnuplot";
  const std::string script = g.str();
  std::fwrite(script.data(), 1, script.size(), pipe);
  const int rc = pclose(pipe);
  if (rc != 0) return "gnuplot exited with status " + std::to_string(rc);
  return "";
}

}  // namespace hallux::fit_toe
