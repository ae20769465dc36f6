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
                r.series.samples.size(), r.series.samples.back().t, r.series.commands_matched, r.series.plans_matched,
                m.knee_peaks.size(), m.outcome.text.c_str());
  return buf;
}

void check_readable(const std::string& option, const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(option + ": cannot read '" + path +
                     "': " + (std::filesystem::exists(path) ? "not a file" : "no such file"));
}

}  // namespace

ExtraRun parse_extra_run(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--extra '" + text + "': expected LABEL=LOG, e.g. toe-k30=walk-toe-k30.lcmlog");
  ExtraRun run{text.substr(0, eq), text.substr(eq + 1)};
  for (char c : run.label)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
      throw InputError("--extra '" + text +
                       "': the label may hold only letters, digits, '.', '_' and '-' (it names "
                       "a file)");
  if (run.label == "toe" || run.label == "flat")
    throw InputError("--extra '" + text + "': 'toe' and 'flat' are --toe's and --flat's labels; choose another");
  return run;
}

ReportResult make_walk_report(const ReportOptions& options, std::ostream& progress) {
  if (options.toe_log.empty() && options.flat_log.empty())
    throw InputError("no log given: pass --toe LOG and/or --flat LOG");
  struct Input {
    std::string label, path, option;
  };
  std::vector<Input> inputs;
  if (!options.toe_log.empty()) inputs.push_back({"toe", options.toe_log, "--toe"});
  if (!options.flat_log.empty()) inputs.push_back({"flat", options.flat_log, "--flat"});
  for (const ExtraRun& e : options.extra) inputs.push_back({e.label, e.log, "--extra " + e.label});
  // Check every input before the slow part, so a typo fails at once.
  std::set<std::string> labels;
  for (const Input& in : inputs) {
    if (!labels.insert(in.label).second) throw InputError(in.option + ": the label '" + in.label + "' is given twice");
    check_readable(in.option, in.path);
  }
  std::string terminal;
  if (options.plots) {
    terminal = png_terminal();
    if (terminal.empty())
      throw InputError("gnuplot with a PNG terminal not found: install gnuplot-nox, or pass --no-plots");
  }

  ReportResult result;
  for (const Input& in : inputs) {
    progress << "reading " << in.label << " log " << in.path << " ...\n" << std::flush;
    result.runs.push_back(analyse_log(in.label, in.path, options.metrics, in.option));
    const ModelRun& run = result.runs.back();
    for (const std::string& p : run.log_problems) progress << "  warning: " << p << '\n';
    progress << "  " << summary(run) << '\n';
    // Swapped logs give a report that looks plausible: say so.
    if ((in.label == "toe" || in.label == "flat") && run.series.has_toes != (in.label == "toe"))
      progress << "  warning: the --" << in.label << " log's model '" << run.series.model_name << "' "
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
