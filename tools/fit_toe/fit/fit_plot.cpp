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

// Runs the script through gnuplot, keeping it beside the PNG.
std::string run_gnuplot(const std::string& png, const std::string& script) {
  std::ofstream(png + ".gp") << script;
  FILE* pipe = popen("gnuplot 2>&1", "w");
  if (!pipe) return "could not start gnuplot";
  std::fwrite(script.data(), 1, script.size(), pipe);
  const int rc = pclose(pipe);
  if (rc != 0) return "gnuplot exited with status " + std::to_string(rc);
  return "";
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

  return run_gnuplot(png, g.str());
}

std::string plot_cost_png(const std::string& png, const FitResult& fit, const std::optional<Identifiability>& id) {
  std::ostringstream g;
  g << "$scan << EOD\n";
  for (const Evaluated& e : fit.scan)
    if (e.sim.walked) g << e.sim.spring.stiffness << ' ' << e.cost << '\n';
  g << "EOD\n$fit << EOD\n" << fit.fitted.stiffness << ' ' << fit.at_fitted.cost << "\nEOD\n";
  const double need = kIdentifiedCostRatio * fit.at_fitted.cost;
  std::ostringstream title;
  if (!id)
    title << "too few walks to judge the fit";
  else if (id->identified)
    title << "the data pin the toe stiffness";
  else
    title << "the data do not pin the toe stiffness: a bound's cost is below " << kIdentifiedCostRatio
          << "x the fitted cost";
  g << "set terminal pngcairo size 900,520 font 'sans,11'\n"
    << "set output " << quoted(png) << "\n"
    << "set title " << quoted(title.str())
    << "\nset logscale x\nset grid\nset key top right\nset xlabel 'toe stiffness k [N m/rad]'\n"
    << "set ylabel 'cost (half the weighted mean squared error, BW^2)'\n"
    << "set object 1 rect from " << kHumanScaledStiffnessMin << ", graph 0 to " << kHumanScaledStiffnessMax
    << ", graph 1 fc rgb '#2ca02c' fs transparent solid 0.15 noborder behind\n"
    << "set label 1 'people, scaled to Atlas' at " << kHumanScaledStiffnessMin * 1.03
    << ", graph 0.05 tc rgb '#1a7a1a'\nset xrange [15:6000]\n"
    << "plot $scan using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4' title 'scan', "
    << "$fit using 1:2 with points pt 9 ps 2.5 lc rgb '#d62728' title 'fitted', " << need
    << " with lines dt 2 lc rgb '#444444' title '" << kIdentifiedCostRatio << " x fitted cost'\n"
    << "set output\n";
  return run_gnuplot(png, g.str());
}

}  // namespace hallux::fit_toe
