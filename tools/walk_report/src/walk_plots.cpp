#include "hallux/walk_report/walk_plots.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hallux/walk_report/gnuplot_draw.hpp"
#include "hallux/walk_report/series_csv.hpp"
#include "stance_plots.hpp"

namespace hallux::walk_report {
namespace {

// Events marked by colour; which model they belong to by dash type.
constexpr const char* kStrikeColour = "#2ca02c";
constexpr const char* kToeOffColour = "#9467bd";
const char* model_dash(const std::string& label) { return label == "toe" ? "3" : "4"; }

std::string csv_name(const ModelRun& r) { return "walk-" + r.label + ".csv"; }

std::string header(const std::string& terminal, const std::string& png, const std::string& title) {
  std::ostringstream g;
  g << "set terminal " << terminal << " size 1100,850" << (terminal == "pngcairo" ? " font 'sans,10'" : "")
    << " noenhanced\n"
    << "set output " << gp_quoted(png) << "\n"
    << "set datafile separator comma\nset datafile columnheaders\n"
    << "set grid\nset key top right box opaque\nset lmargin 12\nset rmargin 4\n"
    << "set multiplot layout 2,1 title " << gp_quoted(title) << "\n";
  return g.str();
}

std::string vline(double t, const char* colour, const char* dash) {
  std::ostringstream g;
  g.precision(9);
  g << "set arrow from " << t << ", graph 0 to " << t << ", graph 1 nohead lw 2 lc rgb '" << colour << "' dt " << dash
    << "\n";
  return g.str();
}

// Dotted heel-strike and toe-off lines of one run, and their key entries.
std::string event_marks(const ModelRun& r, std::string& key) {
  std::string g;
  for (const ContactEvent& e : r.metrics.left_events)
    g += vline(e.t, e.edge == ContactEdge::HeelStrike ? kStrikeColour : kToeOffColour, model_dash(r.label));
  key += ", keyentry with lines lw 2 dt " + std::string(model_dash(r.label)) + " lc rgb '" + kStrikeColour +
         "' title '" + r.label + ": heel strike'";
  key += ", keyentry with lines lw 2 dt " + std::string(model_dash(r.label)) + " lc rgb '" + kToeOffColour +
         "' title '" + r.label + ": toe-off'";
  return g;
}

// Where a run fell, failed or was cut short: a solid grey line and its name.
std::string outcome_marks(const std::vector<const ModelRun*>& runs) {
  std::ostringstream g;
  for (const ModelRun* r : runs) {
    if (r->metrics.outcome.kind == Outcome::Completed) continue;
    g << vline(r->metrics.outcome.t, "#555555", "1");
    g << "set label " << gp_quoted(r->label + ": " + to_string(r->metrics.outcome.kind)) << " at "
      << r->metrics.outcome.t << ", graph 0.5 rotate by 90 center offset -0.8,0 tc rgb '#555555' font ',8'\n";
  }
  return g.str();
}

// `plot` of one column against t for each run.
std::string curves(const std::vector<const ModelRun*>& runs, const std::string& column, const std::string& what) {
  std::ostringstream g;
  g << "plot ";
  for (std::size_t i = 0; i < runs.size(); ++i)
    g << (i ? ", " : "") << gp_quoted(csv_name(*runs[i])) << " using " << series_column("t") << ':'
      << series_column(column) << " with lines lw 2 lc rgb '" << model_colour(runs[i]->label) << "' title "
      << gp_quoted(runs[i]->label + (what.empty() ? "" : ": " + what));
  return g.str();
}

std::string fig4(const std::vector<const ModelRun*>& runs, const std::string& terminal) {
  std::ostringstream g;
  g << header(terminal, "fig4.png", "Fig. 4: left knee angle and CoM height, with the left knee state transitions");
  std::string key;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const ModelRun& r = *runs[k];
    // Labels of the two models at opposite ends of the panel, so they do not overlap.
    const bool top = k == 0;
    for (const KneeTransition& tr : r.metrics.left_knee_transitions) {
      g << vline(tr.t, model_colour(r.label), "2");
      g << "set label " << gp_quoted(knee_state_name(tr.to)) << " at " << tr.t << ", graph "
        << (top ? "0.98 rotate by 90 right" : "0.02 rotate by 90 left") << " offset -0.6,0 tc rgb '"
        << model_colour(r.label) << "' font ',8'\n";
    }
    if (!r.metrics.left_knee_transitions.empty())
      key += ", keyentry with lines lw 1.2 dt 2 lc rgb '" + std::string(model_colour(r.label)) + "' title '" + r.label +
             ": knee state change'";
  }
  g << outcome_marks(runs) << "set ylabel 'left knee angle [rad]'\nset xlabel 't [s]'\n"
    << curves(runs, "knee_l", "l_leg_kny") << key << "\nunset label\n"
    << "set ylabel 'CoM height [m]'\n"
    << curves(runs, "com_z", "CoM z") << "\nunset multiplot\n";
  return g.str();
}

std::string fig5(const std::vector<const ModelRun*>& runs, const std::string& terminal) {
  std::ostringstream g;
  g << header(terminal, "fig5.png", "Fig. 5: left toe joint angle and torque (heel strike / toe-off dotted)");
  std::string key;
  for (const ModelRun* r : runs) g << event_marks(*r, key);
  g << outcome_marks(runs) << "set ylabel 'left toe angle [rad]'\nset xlabel 't [s]'\n"
    << curves(runs, "toe_l", "l_leg_toe") << key << '\n'
    << "set ylabel 'left toe torque [N m]'\n"
    << curves(runs, "toe_tau_l", "l_leg_toe") << "\nunset multiplot\n";
  return g.str();
}

std::string fig6(const std::vector<const ModelRun*>& runs, const std::string& terminal) {
  std::ostringstream g;
  g << header(terminal, "fig6.png", "Fig. 6: left foot ground reaction force (heel strike / toe-off dotted)");
  std::string key;
  for (const ModelRun* r : runs) g << event_marks(*r, key);
  g << outcome_marks(runs) << "set ylabel 'left foot GRF x (forward) [N]'\nset xlabel 't [s]'\n"
    << curves(runs, "grf_l_x", "") << key << '\n'
    << "set ylabel 'left foot GRF z (up) [N]'\n"
    << curves(runs, "grf_l_z", "") << "\nunset multiplot\n";
  return g.str();
}

}  // namespace

std::string png_terminal() {
  for (const char* t : {"pngcairo", "png"}) {
    std::string ignored;
    if (run_capture(std::string("gnuplot -e 'set terminal ") + t + "' 2>&1", ignored) == 0) return t;
  }
  return "";
}

PlotResult write_figures(const std::string& out_dir, const std::vector<ModelRun>& runs, const std::string& terminal) {
  PlotResult result;
  std::vector<const ModelRun*> all, with_toes;
  for (const ModelRun& r : runs) {
    // The two models, each in its colour; further runs (--extra) are table columns only.
    if (r.label != "toe" && r.label != "flat") continue;
    all.push_back(&r);
    if (r.series.has_toes) with_toes.push_back(&r);
  }
  draw(out_dir, "fig4", fig4(all, terminal), result,
       "Fig. 4: left knee angle and CoM height vs time; dashed lines: left knee state changes (label: new state).");
  if (with_toes.empty())
    result.notes.push_back("fig5 (toe angle and torque) not drawn: no log has toe joints (l_leg_toe).");
  else
    draw(out_dir, "fig5", fig5(with_toes, terminal), result,
         std::string("Fig. 5: left toe angle and spring torque vs time; heel strikes and toe-offs dotted.") +
             (with_toes.size() < all.size() ? " Toe model only: the flat-foot model has no toe joint." : ""));
  draw(out_dir, "fig6", fig6(all, terminal), result,
       "Fig. 6: left foot GRF (sole + toe link) x and z vs time; heel strikes and toe-offs dotted.");
  draw_stance_figure(out_dir, all, terminal, result);
  return result;
}

}  // namespace hallux::walk_report
