#include "hallux/walk_report/report_tables.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "stance_tables.hpp"

namespace hallux::walk_report {
namespace {

std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "n/a";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// What the table says about how the run ended and which part the numbers cover.
std::string outcome_text(const ModelRun& r) {
  const WalkMetrics& m = r.metrics;
  if (m.outcome.kind == Outcome::Completed) return "completed";
  std::string t = "**" + m.outcome.text + "**";
  if (m.analysed_end < r.series.samples.size())
    t += "; numbers up to the unfinished step, t=" + fixed(m.t_analysed_end, 3) + " s";
  else
    t += "; numbers for the whole log (no touchdown)";
  return t;
}

// One numeric row of the table: markdown label, CSV column, value, decimals.
struct Row {
  const char* label;
  const char* csv;
  std::function<double(const ModelRun&)> value;
  int decimals;
};

const std::vector<Row>& rows() {
  static const std::vector<Row> r = {
      {"toe spring, from the log [N m/rad]", "toe_stiffness_Nm_per_rad",
       [](const ModelRun& m) { return m.metrics.toe_stiffness; }, 0},
      {"log length [s]", "t_end_s", [](const ModelRun& m) { return m.series.samples.back().t; }, 3},
      {"analysed until [s]", "analysed_until_s", [](const ModelRun& m) { return m.metrics.t_analysed_end; }, 3},
      {"distance walked (CoM x) [m]", "distance_m", [](const ModelRun& m) { return m.metrics.distance; }, 3},
      {"walking window start [s]", "window_begin_s", [](const ModelRun& m) { return m.metrics.t_window_begin; }, 3},
      {"walking window end [s]", "window_end_s", [](const ModelRun& m) { return m.metrics.t_window_end; }, 3},
      {"CoM height mean [m]", "com_z_mean_m", [](const ModelRun& m) { return m.metrics.com_z_mean; }, 4},
      {"CoM height min [m]", "com_z_min_m", [](const ModelRun& m) { return m.metrics.com_z_min; }, 4},
      {"CoM height range [m]", "com_z_range_m", [](const ModelRun& m) { return m.metrics.com_z_range; }, 4},
      {"left heel strikes", "left_heel_strikes",
       [](const ModelRun& m) { return static_cast<double>(m.metrics.knee_peaks.size()); }, 0},
      {"2nd knee peak, mean [rad]", "knee_peak2_mean_rad", [](const ModelRun& m) { return m.metrics.knee_peak_mean; },
       3},
      {"2nd knee peak, max [rad]", "knee_peak2_max_rad", [](const ModelRun& m) { return m.metrics.knee_peak_max; }, 3},
      {"complete left stances", "left_stances",
       [](const ModelRun& m) { return static_cast<double>(m.metrics.toe_off.size()); }, 0},
      {"toe-off GRF x peak [N]", "toe_off_fx_peak_N", [](const ModelRun& m) { return m.metrics.toe_off_fx_max; }, 1},
      {"toe-off GRF z peak [N]", "toe_off_fz_peak_N", [](const ModelRun& m) { return m.metrics.toe_off_fz_max; }, 1},
      {"positive joint work [J]", "positive_work_J", [](const ModelRun& m) { return m.metrics.positive_work; }, 1},
      {"energy per metre [J/m]", "energy_per_m_J_per_m", [](const ModelRun& m) { return m.metrics.energy_per_metre; },
       1},
      {"cost of transport (mechanical)", "cost_of_transport",
       [](const ModelRun& m) { return m.metrics.cost_of_transport; }, 3},
      {"clean stances, both feet", "clean_stances",
       [](const ModelRun& m) { return static_cast<double>(m.metrics.stance.stances.size()); }, 0},
      {"largest raw vertical force [BW]", "max_raw_vertical_bw",
       [](const ModelRun& m) { return m.metrics.stance.max_raw_bw; }, 2},
      {"lift-off load, largest [BW]", "max_liftoff_load_bw",
       [](const ModelRun& m) { return m.metrics.stance.max_liftoff_load_bw; }, 3},
      {"mean stance F1 [BW]", "mean_f1_bw", [](const ModelRun& m) { return m.metrics.stance.mean_points.f1.value; }, 2},
      {"mean stance valley [BW]", "mean_valley_bw",
       [](const ModelRun& m) { return m.metrics.stance.mean_points.valley.value; }, 2},
      {"mean stance F2 [BW]", "mean_f2_bw", [](const ModelRun& m) { return m.metrics.stance.mean_points.f2.value; }, 2},
      {"F2, weakest stance [BW]", "min_f2_bw", [](const ModelRun& m) { return m.metrics.stance.min_f2_bw; }, 2},
      {"mean stance braking peak [BW]", "mean_braking_bw",
       [](const ModelRun& m) { return m.metrics.stance.mean_points.braking.value; }, 3},
      {"mean stance propulsion peak [BW]", "mean_propulsive_bw",
       [](const ModelRun& m) { return m.metrics.stance.mean_points.propulsive.value; }, 3},
      {"propulsion, weakest stance [BW]", "min_propulsive_bw",
       [](const ModelRun& m) { return m.metrics.stance.min_propulsive_bw; }, 3},
      {"mean stance crossover [% stance]", "mean_crossover_pct",
       [](const ModelRun& m) { return m.metrics.stance.mean_points.crossover_percent; }, 0},
      {"RMS from people, vertical [BW]", "rms_vertical_bw",
       [](const ModelRun& m) { return m.metrics.stance.rms_vertical_bw; }, 3},
      {"RMS from people, fore-aft [BW]", "rms_fore_aft_bw",
       [](const ModelRun& m) { return m.metrics.stance.rms_fore_aft_bw; }, 3},
  };
  return r;
}

std::ofstream open_or_throw(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "': check that the directory is writable");
  return out;
}

void per_step_sections(std::ostream& md, const ModelRun& r) {
  const WalkMetrics& m = r.metrics;
  md << "\n### " << r.label << " (" << r.series.path << ", model " << r.series.model_name << ")\n\n";
  for (const ContactEdge edge : {ContactEdge::HeelStrike, ContactEdge::ToeOff}) {
    md << (edge == ContactEdge::HeelStrike ? "Left heel strikes [s]:" : "Left toe-offs [s]:");
    int n = 0;
    for (const ContactEvent& e : m.left_events) {
      if (e.edge != edge) continue;
      md << ' ' << fixed(e.t, 3);
      ++n;
    }
    md << (n ? "" : " none") << "  \n";
  }
  md << '\n';
  if (!m.knee_peaks.empty()) {
    md << "| heel strike [s] | 2nd knee peak [rad] | at [s] | window ended by |\n|---|---|---|---|\n";
    for (const KneePeak& p : m.knee_peaks)
      md << "| " << fixed(p.t_strike, 3) << " | " << fixed(p.angle, 3) << " | " << fixed(p.t, 3) << " | "
         << (p.closed ? "right toe-off" : "left toe-off or end of analysed part") << " |\n";
    md << '\n';
  }
  if (!m.toe_off.empty()) {
    md << "| stance [s] | toe-off GRF x peak [N] | toe-off GRF z peak [N] |\n|---|---|---|\n";
    for (const ToeOffGrf& g : m.toe_off)
      md << "| " << fixed(g.t_strike, 3) << " .. " << fixed(g.t_toe_off, 3) << " | " << fixed(g.fx, 1) << " | "
         << fixed(g.fz, 1) << " |\n";
    md << '\n';
  }
  write_stance_section(md, r);
  md << "Work counted over " << r.series.actuated_joints.size() << " actuated joints ("
     << (r.series.actuated_from_command ? "those JOINT_COMMAND names" : "no JOINT_COMMAND: every joint but *_toe")
     << "); " << r.series.commands_matched << " of " << r.series.samples.size() << " ticks have a JOINT_COMMAND, "
     << r.series.plans_matched << " a WALKING_PLAN.\n";
  if (!m.window.from_plan) md << "No swing in the WALKING_PLAN messages: the walking window is the whole log.\n";
}

}  // namespace

void write_report_csv(const std::string& path, const std::vector<ModelRun>& runs) {
  std::ofstream out = open_or_throw(path);
  out << "model,log,model_name,outcome,outcome_detail";
  for (const Row& row : rows()) out << ',' << row.csv;
  out << '\n';
  for (const ModelRun& r : runs) {
    out << csv_field(r.label) << ',' << csv_field(r.series.path) << ',' << csv_field(r.series.model_name) << ','
        << to_string(r.metrics.outcome.kind) << ',' << csv_field(r.metrics.outcome.text);
    for (const Row& row : rows()) out << ',' << csv_number(row.value(r));
    out << '\n';
  }
  if (!out) throw std::runtime_error("writing '" + path + "' failed (disk full?)");
}

void write_report_md(const std::string& path, const std::vector<ModelRun>& runs, const MetricOptions& options,
                     const std::vector<Figure>& figures, const std::vector<std::string>& notes) {
  std::ofstream md = open_or_throw(path);
  md << "# Walk report\n\nToe joints versus flat feet, as in Agarwal & Popovic, Figs. 4-6 and Sec. V.\n\n";
  md << "| |";
  for (const ModelRun& r : runs) md << ' ' << r.label << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < runs.size(); ++i) md << "---|";
  md << "\n| outcome |";
  for (const ModelRun& r : runs) md << ' ' << outcome_text(r) << " |";
  md << '\n';
  for (const Row& row : rows()) {
    md << "| " << row.label << " |";
    for (const ModelRun& r : runs) md << ' ' << fixed(row.value(r), row.decimals) << " |";
    md << '\n';
  }
  const int fraction = static_cast<int>(options.toe_off_fraction * 100.0 + 0.5);
  md << "\n## Definitions\n\n"
     << "* **Heel strike / toe-off**: rising / falling edge of the left foot's contact (sole or toe link in "
        "contact, ROBOT_STATE foot_contact or toe_contact); a contact change that lasts under "
     << fixed(options.contact_hold * 1e3, 0)
     << " ms is chatter and is merged into its neighbours, and an edge is dated at the chatter's first sample.\n"
     << "* **Analysed part**: the whole log of a completed run; for one that fell, failed, was cut short or "
        "ended mid-walk, what was walked: the log up to the start of the step it did not finish (the first "
        "single support in WALKING_PLAN after the last touchdown, i.e. the double support after the last "
        "touchdown is kept).\n"
     << "* **Distance walked**: CoM x at the end of the analysed part minus CoM x at the first sample.\n"
     << "* **Walking window**: from the first tick of single support in WALKING_PLAN (first swing start) to the "
        "last tick where single support ends (last touchdown), within the analysed part.  CoM height mean, min "
        "and range (max - min) are over this window.\n"
     << "* **2nd knee peak**: for each left heel strike, the maximum left knee angle (l_leg_kny) from the heel "
        "strike to the end of the double support that follows it: the right foot's next toe-off (or the next "
        "left toe-off or the end of the analysed part, if earlier).  The first peak of a step is the swing's "
        "knee bend; this one is the leading leg's bend under load (paper, Sec. V).  Mean and max over the left "
        "heel strikes.\n"
     << "* **Toe-off GRF peak**: left-foot ground reaction force (sole + toe link, world x forward and z up, "
        "20 Hz zero-lag low-pass); for each complete left stance (heel strike to toe-off) the maximum of x and of z "
        "over its last "
     << fraction << " % of time; the table gives the maximum over the stances.\n"
     << "* **Positive joint work**: sum over actuated joints j of the integral of max(tau_j qd_j, 0) dt "
        "(ROBOT_STATE tau = applied torque), trapezoid rule, over the analysed part; toe springs are passive "
        "and not counted.  **Energy per metre** = that work / distance (n/a under 1 cm).\n"
     << "* **Toe spring, from the log**: k of the toe joints' torque tau = -k theta (ROBOT_STATE), least "
        "squares over the whole log and both toes; n/a without toe joints.  The plant logs that torque as its "
        "spring's -k theta - b dtheta/dt, so this reads back the spring the run had (a check that a column is "
        "the run it claims), not an independent measurement.\n"
     << "* Knee states (JOINT_COMMAND knee_state): 0 Straighten, 1 Straight, 2 Collapse, 3 Bent, -1 none.\n";
  write_stance_definitions(md, options);
  if (std::any_of(runs.begin(), runs.end(), [](const ModelRun& r) { return r.label != "toe" && r.label != "flat"; }))
    md << "* **Further columns** (`--extra LABEL=LOG`): more walks, in the table and the per-step lists but "
          "not in the figures; the label says what differs (tools/main-job's `toe-kK`: the toe model with a "
          "toe spring of K N m/rad).\n";
  md << "\n## Per step\n";
  for (const ModelRun& r : runs) per_step_sections(md, r);
  md << "\n## Figures\n\n";
  for (const Figure& f : figures) md << "![" << f.caption << "](" << f.file << ")\n\n" << f.caption << "\n\n";
  for (const std::string& n : notes) md << "* " << n << '\n';
  if (!md) throw std::runtime_error("writing '" + path + "' failed (disk full?)");
}

}  // namespace hallux::walk_report
