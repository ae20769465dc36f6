#include "stance_plots.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "grf/human_band.hpp"
#include "hallux/walk_report/gnuplot_draw.hpp"

namespace hallux::walk_report {
namespace {

std::string csv_name(const ModelRun& r) { return "stance-" + r.label + ".csv"; }

// percent, human mean/SD, robot mean/SD (vertical then fore-aft), then each stance's vertical and fore-aft.
void write_stance_csv(const std::string& path, const StanceSummary& s) {
  const grf::Profile h = grf::human_band();
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << "percent,human_v,human_v_sd,human_fa,human_fa_sd,robot_v,robot_v_sd,robot_fa,robot_fa_sd";
  for (std::size_t k = 0; k < s.stances.size(); ++k) out << ",v" << k << ",fa" << k;
  out << '\n';
  const bool have = s.mean.n_stances > 0;
  for (std::size_t i = 0; i < h.percent.size(); ++i) {
    out << h.percent[i] << ',' << h.vertical_mean[i] << ',' << h.vertical_sd[i] << ',' << h.fore_aft_mean[i] << ','
        << h.fore_aft_sd[i];
    if (have && i < s.mean.percent.size())
      out << ',' << s.mean.vertical_mean[i] << ',' << s.mean.vertical_sd[i] << ',' << s.mean.fore_aft_mean[i] << ','
          << s.mean.fore_aft_sd[i];
    else
      out << ",,,,";
    for (const StanceMetrics& m : s.stances)
      out << ',' << (i < m.profile.vertical.size() ? m.profile.vertical[i] : 0.0) << ','
          << (i < m.profile.fore_aft.size() ? m.profile.fore_aft[i] : 0.0);
    out << '\n';
  }
}

// One panel: the human band and mean, the robot's stances thin, its mean thick.
std::string panel(const ModelRun& r, bool vertical) {
  const std::string f = gp_quoted(csv_name(r));
  const int h = vertical ? 2 : 4, robot = vertical ? 6 : 8, first = vertical ? 10 : 11;
  std::ostringstream g;
  g << "set title " << gp_quoted(r.label + ": " + (vertical ? "vertical" : "fore-aft (+ propulsive)")) << "\n"
    << "set ylabel " << gp_quoted(vertical ? "vertical GRF [BW]" : "fore-aft GRF [BW]") << "\n"
    << "plot " << f << " using 1:($" << h << "-$" << h + 1 << "):($" << h << "+$" << h + 1
    << ") with filledcurves lc rgb '#bbbbbb' fs transparent solid 0.5 title 'people: mean +- SD', " << f
    << " using 1:" << h << " with lines lw 2 dt 2 lc rgb '#444444' title 'people: mean'";
  for (std::size_t k = 0; k < r.metrics.stance.stances.size(); ++k)
    g << ", " << f << " using 1:" << first + 2 * static_cast<int>(k) << " with lines lw 0.6 lc rgb '"
      << model_colour(r.label) << "' notitle";
  if (r.metrics.stance.mean.n_stances > 0)
    g << ", " << f << " using 1:" << robot << " with lines lw 3 lc rgb '" << model_colour(r.label) << "' title "
      << gp_quoted(r.label + ": mean of " + std::to_string(r.metrics.stance.stances.size()) + " stances");
  g << "\n";
  return g.str();
}

}  // namespace

void draw_stance_figure(const std::string& out_dir, const std::vector<const ModelRun*>& runs,
                        const std::string& terminal, PlotResult& result) {
  if (runs.empty()) return;
  for (const ModelRun* r : runs) write_stance_csv(out_dir + "/" + csv_name(*r), r->metrics.stance);
  std::ostringstream g;
  g << "set terminal " << terminal << " size " << 550 * runs.size() << ",850"
    << (terminal == "pngcairo" ? " font 'sans,10'" : "") << " noenhanced\n"
    << "set output 'stance.png'\nset datafile separator comma\nset datafile columnheaders\n"
    << "set grid\nset key top right box opaque font ',8'\nset xlabel '% stance'\nset xrange [0:100]\n"
    << "set multiplot layout 2," << runs.size()
    << " title 'Stance GRF of every clean stance of both feet (20 Hz zero-lag low-pass) over people'\n";
  g << "set yrange [-0.1:2.0]\n";
  for (const ModelRun* r : runs) g << panel(*r, true);
  g << "set yrange [-0.4:0.4]\n";
  for (const ModelRun* r : runs) g << panel(*r, false);
  g << "unset multiplot\n";
  draw(out_dir, "stance", g.str(), result,
       "Stance GRF in body weights against % stance: each model's clean stances (thin) and their mean (thick) "
       "over the human mean +- SD of 39 stances (grey; docs/human-grf.md).");
}

}  // namespace hallux::walk_report
