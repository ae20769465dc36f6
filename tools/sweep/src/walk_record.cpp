#include "hallux/sweep/walk_record.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

namespace hallux::sweep {
namespace {

const char* const kHeader = "# hallux-sweep-walk result";

std::string text(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

const std::vector<MetricInfo>& metric_list() {
  static const std::vector<MetricInfo> list = {
      {"outcome", "", "completed, fell or error (hallux-walk's verdict)"},
      {"completed", "", "1 when the walk completed, else 0"},
      {"end_time", "s", "simulated time the run ended"},
      {"fall_time", "s", "when it fell (empty if it did not)"},
      {"distance", "m", "CoM x travel over the analysed part (hallux-walk-report)"},
      {"max_slide", "m", "largest slide of a foot in planned support"},
      {"final_foot_error", "m", "mean distance of the final feet from the replanned final footholds"},
      {"knee_peak_mean", "rad", "second knee-angle peak of the left steps, mean (report)"},
      {"knee_peak_max", "rad", "... largest"},
      {"com_z_mean", "m", "CoM height over the walking window (report)"},
      {"com_z_range", "m", "CoM height range over the walking window (report)"},
      {"toe_off_fx_max", "N", "largest left-foot GRF x at toe-off (report)"},
      {"toe_off_fz_max", "N", "largest left-foot GRF z at toe-off (report)"},
      {"positive_work", "J", "positive joint work over the analysed part (report)"},
      {"energy_per_metre", "J/m", "positive work per metre of distance (report)"},
      {"cost_of_transport", "", "positive work / (body weight x distance) (report)"},
      {"stances", "", "clean stances of both feet (report's gait-lab numbers)"},
      {"f1_bw", "BW", "mean stance's first vertical force peak (report)"},
      {"valley_bw", "BW", "mean stance's vertical force valley (report)"},
      {"f2_bw", "BW", "mean stance's second vertical force peak, push-off (report)"},
      {"braking_bw", "BW", "mean stance's peak braking force (report)"},
      {"propulsion_bw", "BW", "mean stance's peak propulsive force (report)"},
      {"min_f2_bw", "BW", "weakest stance's F2 (report)"},
      {"min_propulsion_bw", "BW", "weakest stance's propulsive peak (report)"},
      {"max_raw_bw", "BW", "largest raw vertical force of either foot (report)"},
      {"max_liftoff_load_bw", "BW", "largest load a foot lifted off with (report)"},
      {"rms_vertical_bw", "BW", "mean stance's vertical force RMS from the human mean (report)"},
      {"rms_fore_aft_bw", "BW", "mean stance's fore-aft force RMS from the human mean (report)"},
      {"toe_stiffness_estimate", "N m/rad", "toe spring estimated from the log (report)"},
      {"replans", "", "touchdown replans"},
      {"step_adjustments", "", "steps moved by ICP step adjustment"},
      {"message", "", "how the walk ended, one line"},
  };
  return list;
}

const std::string& WalkRecord::value(const std::string& metric) const {
  const auto& list = metric_list();
  for (size_t i = 0; i < list.size(); ++i)
    if (metric == list[i].name) return values.at(i);
  throw SweepError("no metric '" + metric + "'");
}

double WalkRecord::number(const std::string& metric) const {
  const std::string& v = value(metric);
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  try {
    return std::stod(v);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

WalkRecord make_record(const WalkSpec& walk, const walk::WalkResult& r, const walk_report::WalkMetrics& m) {
  WalkRecord rec;
  rec.walk = walk;
  const bool fell = r.end == walk::WalkEnd::Fell;
  const double feet =
      0.5 * ((r.feet[0].xy() - r.replanned_final[0].xy()).norm() + (r.feet[1].xy() - r.replanned_final[1].xy()).norm());
  const walk_report::StanceSummary& st = m.stance;
  const bool mean = st.mean.n_stances > 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::string message = r.message;
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  rec.values = {walk::to_string(r.end),
                r.end == walk::WalkEnd::Completed ? "1" : "0",
                text(r.end_time),
                fell ? text(r.end_time) : "",
                text(m.distance),
                text(r.max_slide),
                text(feet),
                text(m.knee_peak_mean),
                text(m.knee_peak_max),
                text(m.com_z_mean),
                text(m.com_z_range),
                text(m.toe_off_fx_max),
                text(m.toe_off_fz_max),
                text(m.positive_work),
                text(m.energy_per_metre),
                text(m.cost_of_transport),
                std::to_string(st.stances.size()),
                text(mean ? st.mean_points.f1.value : nan),
                text(mean ? st.mean_points.valley.value : nan),
                text(mean ? st.mean_points.f2.value : nan),
                text(mean ? st.mean_points.braking.value : nan),
                text(mean ? st.mean_points.propulsive.value : nan),
                text(st.min_f2_bw),
                text(st.min_propulsive_bw),
                text(st.max_raw_bw),
                text(st.max_liftoff_load_bw),
                text(st.rms_vertical_bw),
                text(st.rms_fore_aft_bw),
                text(m.toe_stiffness),
                std::to_string(r.replans),
                std::to_string(r.step_adjustments.size()),
                message};
  return rec;
}

void write_record(const WalkRecord& r, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw SweepError("cannot write '" + tmp + "': check the --out directory");
    out << kHeader << "\n";
    out << "index = " << r.walk.index << "\n";
    out << "model = " << r.walk.model << "\n";
    for (const Setting& s : r.walk.fixed) out << "set." << s.first << " = " << s.second << "\n";
    for (const Setting& s : r.walk.axes) out << "axis." << s.first << " = " << s.second << "\n";
    const auto& list = metric_list();
    for (size_t i = 0; i < list.size(); ++i) out << list[i].name << " = " << r.values.at(i) << "\n";
    if (!out.flush()) throw SweepError("cannot write '" + tmp + "' (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw SweepError("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

WalkRecord read_record(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SweepError("cannot read '" + path + "'");
  WalkRecord r;
  const auto& list = metric_list();
  r.values.assign(list.size(), "");
  std::vector<bool> seen(list.size(), false);
  bool header = false, have_index = false, have_model = false;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string at = path + ":" + std::to_string(number) + ": ";
    if (number == 1) {
      header = trim(line) == kHeader;
      if (!header) throw SweepError(at + "not a hallux-sweep-walk result (first line '" + line + "')");
      continue;
    }
    const size_t eq = line.find(" = ");
    if (eq == std::string::npos) {
      if (trim(line).empty()) continue;
      throw SweepError(at + "expected 'key = value', got '" + line + "'");
    }
    const std::string key = line.substr(0, eq), value = line.substr(eq + 3);
    if (key == "index") {
      try {
        r.walk.index = std::stoi(value);
      } catch (const std::exception&) {
        throw SweepError(at + "index '" + value + "' is not a number");
      }
      have_index = true;
    } else if (key == "model") {
      r.walk.model = value;
      have_model = true;
    } else if (key.rfind("set.", 0) == 0) {
      r.walk.fixed.push_back({key.substr(4), value});
    } else if (key.rfind("axis.", 0) == 0) {
      r.walk.axes.push_back({key.substr(5), value});
    } else {
      size_t i = 0;
      while (i < list.size() && key != list[i].name) ++i;
      if (i == list.size()) throw SweepError(at + "unknown key '" + key + "'");
      r.values[i] = value;
      seen[i] = true;
    }
  }
  if (!header) throw SweepError("'" + path + "' is empty");
  if (!have_index || !have_model) throw SweepError(path + ": no index or model line");
  for (size_t i = 0; i < list.size(); ++i)
    if (!seen[i]) throw SweepError(path + ": no '" + list[i].name + "' line (written by another version?)");
  return r;
}

}  // namespace hallux::sweep
