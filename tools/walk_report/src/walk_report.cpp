#include "hallux/walk_report/walk_report.hpp"

#include <cstdio>
#include <filesystem>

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

}  // namespace

ReportResult make_walk_report(const ReportOptions& options, std::ostream& progress) {
  if (options.toe_log.empty() && options.flat_log.empty())
    throw InputError("no log given: pass --toe LOG and/or --flat LOG");
  // Check every input before the slow part, so a typo fails at once.
  for (const std::string* p : {&options.toe_log, &options.flat_log})
    if (!p->empty() && !std::filesystem::is_regular_file(*p))
      throw InputError(std::string(p == &options.toe_log ? "--toe" : "--flat") + ": cannot read '" + *p + "': " +
                       (std::filesystem::exists(*p) ? "not a file" : "no such file"));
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
    plots = write_figures(dir, result.runs, terminal);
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
