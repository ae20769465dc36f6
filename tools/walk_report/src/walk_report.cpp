#include "hallux/walk_report/walk_report.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <set>

#include "hallux/walk_report/report_tables.hpp"
#include "hallux/walk_report/series_csv.hpp"
#include "hallux/walk_report/walk_plots.hpp"

namespace hallux::walk_report {
namespace {

std::string summary(const ModelRun& r) {
  const WalkMetrics& m = r.metrics;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%zu states (%.3f s), %lld commands, %lld plans; %zu left heel strikes; %s",
                r.series.samples.size(), r.series.samples.back().t, r.series.commands_matched,
                r.series.plans_matched, m.knee_peaks.size(), m.outcome.text.c_str());
  return buf;
}

void check_readable(const std::string& option, const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(option + ": cannot read '" + path + "': " +
                     (std::filesystem::exists(path) ? "not a file" : "no such file"));
}

}  // namespace

ExtraRun parse_extra_run(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--extra '" + text + "': expected LABEL=LOG, e.g. toe-k30=walk-toe-k30.lcmlog");
  ExtraRun run{text.substr(0, eq), text.substr(eq + 1)};
  for (char c : run.label)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
      throw InputError("--extra '" + text + "': the label may hold only letters, digits, '.', '_' and '-' (it names "
                       "a file)");
  if (run.label == "toe" || run.label == "flat")
    throw InputError("--extra '" + text + "': 'toe' and 'flat' are --toe's and --flat's labels; choose another");
  return run;
}

ReportResult make_walk_report(const ReportOptions& options, std::ostream& progress) {
  if (options.toe_log.empty() && options.flat_log.empty())
    throw InputError("no log given: pass --toe LOG and/or --flat LOG");
  // Check every input before the slow part, so a typo fails at once.
  if (!options.toe_log.empty()) check_readable("--toe", options.toe_log);
  if (!options.flat_log.empty()) check_readable("--flat", options.flat_log);
  std::set<std::string> labels = {"toe", "flat"};
  for (const ExtraRun& e : options.extra) {
    if (!labels.insert(e.label).second) throw InputError("--extra: the label '" + e.label + "' is given twice");
    check_readable("--extra " + e.label, e.log);
  }
  std::string terminal;
  if (options.plots) {
    terminal = png_terminal();
    if (terminal.empty())
      throw InputError("gnuplot with a PNG terminal not found: install gnuplot-nox, or pass --no-plots");
  }

  ReportResult result;
  for (const auto& [label, path] : {std::pair{"toe", options.toe_log}, std::pair{"flat", options.flat_log}}) {
    if (path.empty()) continue;
    progress << "reading " << label << " log " << path << " ...\n" << std::flush;
    result.runs.push_back(analyse_log(label, path, options.metrics));
    const ModelRun& run = result.runs.back();
    progress << "  " << summary(run) << '\n';
    // Swapped logs give a report that looks plausible: say so.
    if (run.series.has_toes != (run.label == std::string("toe")))
      progress << "  warning: the --" << label << " log's model '" << run.series.model_name << "' "
               << (run.series.has_toes ? "has" : "has no") << " toe joints: are --toe and --flat swapped?\n";
  }
  const std::size_t in_figures = result.runs.size();
  for (const ExtraRun& e : options.extra) {
    progress << "reading " << e.label << " log " << e.log << " ...\n" << std::flush;
    result.runs.push_back(analyse_log(e.label, e.log, options.metrics, "--extra " + e.label));
    progress << "  " << summary(result.runs.back()) << '\n';
  }

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) throw std::runtime_error("cannot create '" + options.out_dir + "': " + ec.message());
  const std::string dir = options.out_dir;
  for (const ModelRun& r : result.runs) {
    const std::string csv = dir + "/walk-" + r.label + ".csv";
    write_series_csv(csv, r.series);
    result.files.push_back(csv);
  }
  PlotResult plots;
  if (options.plots) {
    progress << "drawing figures with gnuplot (" << terminal << ") ...\n" << std::flush;
    const std::vector<ModelRun> figure_runs(result.runs.begin(), result.runs.begin() + static_cast<long>(in_figures));
    plots = write_figures(dir, figure_runs, terminal);
    for (const Figure& f : plots.figures) result.files.push_back(dir + "/" + f.file);
  } else {
    plots.notes.push_back("figures not drawn (--no-plots).");
  }
  write_report_csv(dir + "/report.csv", result.runs);
  write_report_md(dir + "/report.md", result.runs, options.metrics, plots.figures, plots.notes);
  result.files.push_back(dir + "/report.csv");
  result.files.push_back(dir + "/report.md");
  for (const std::string& f : result.files) progress << "wrote " << f << '\n';
  return result;
}

}  // namespace hallux::walk_report
