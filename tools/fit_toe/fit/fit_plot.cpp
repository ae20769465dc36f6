#include "fit/fit_plot.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace hallux::fit_toe {
namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string plot_fit_png(const std::string& png, const grf::Profile& human, const std::vector<Curve>& robot,
                         const std::string& title) {
  // Columns: % stance, human v, human v sd, human x, human x sd, then v, x per robot curve.
  std::ostringstream g;
  g << "$d << EOD\n";
  for (std::size_t i = 0; i < human.percent.size(); ++i) {
    g << human.percent[i] << ' ' << human.vertical_mean[i] << ' ' << human.vertical_sd[i] << ' '
      << human.fore_aft_mean[i] << ' ' << human.fore_aft_sd[i];
    for (const Curve& c : robot)
      if (c.profile.percent.size() == human.percent.size())
        g << ' ' << c.profile.vertical_mean[i] << ' ' << c.profile.fore_aft_mean[i];
      else
        g << " NaN NaN";
    g << '\n';
  }
  g << "EOD\n"
    << "set terminal pngcairo size 900,900 font 'sans,11'\n"
    << "set output " << quoted(png) << "\n"
    << "set multiplot layout 2,1 title " << quoted(title) << "\n"
    << "set grid\nset xrange [0:100]\nset key top right\nset style fill transparent solid 0.2 noborder\n";
  auto panel = [&](int mean_col, int sd_col, int robot_offset, const char* ylabel) {
    g << "set ylabel " << quoted(ylabel) << "\n";
    g << "plot $d using 1:($" << mean_col << "-$" << sd_col << "):($" << mean_col << "+$" << sd_col
      << ") with filledcurves lc rgb '#888888' title 'human +- SD', $d using 1:" << mean_col
      << " with lines lw 3 lc rgb '#222222' title 'human (n=" << human.n_stances << ")'";
    for (std::size_t c = 0; c < robot.size(); ++c)
      g << ", $d using 1:" << 6 + 2 * c + robot_offset << " with lines lw 2 dt " << robot[c].dash << " lc rgb "
        << quoted(robot[c].colour) << " title " << quoted(robot[c].title);
    g << "\n";
  };
  panel(2, 3, 0, "vertical GRF [BW]");
  g << "set xlabel 'stance [%]'\nset xzeroaxis lt -1\n";
  panel(4, 5, 1, "fore-aft GRF [BW]  (- braking, + propulsive)");
  g << "unset multiplot\nset output\n";

  const std::string script = g.str();
  std::ofstream(png + ".gp") << script;
  FILE* pipe = popen("gnuplot 2>&1", "w");
  if (!pipe) return "could not start gnuplot";
  std::fwrite(script.data(), 1, script.size(), pipe);
  const int rc = pclose(pipe);
  if (rc != 0) return "gnuplot exited with status " + std::to_string(rc);
  return "";
}

}  // namespace hallux::fit_toe
