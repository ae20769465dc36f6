// hallux-walk-report as a function: logs in, CSVs, figures and the table out.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "hallux/walk_report/model_run.hpp"

namespace hallux::walk_report {

// A further walk for the table only (e.g. the toe model at another toe
// stiffness): its label names its column and its CSV, walk-LABEL.csv.
struct ExtraRun {
  std::string label, log;
};

struct ReportOptions {
  std::string toe_log, flat_log;  // at least one
  std::vector<ExtraRun> extra;    // more table columns after toe and flat; not in the figures
  std::string out_dir;            // created if missing
  MetricOptions metrics;
  bool plots = true;
};

struct ReportResult {
  std::vector<ModelRun> runs;
  std::vector<std::string> files;  // everything written, full paths
};

// "LABEL=LOG" as --extra takes it; InputError names what is wrong (a label is
// letters, digits, '.', '_' and '-', not "toe" or "flat").
ExtraRun parse_extra_run(const std::string& text);

// Progress lines go to `progress`.  Throws InputError for bad input (no log
// given, missing file, no ROBOT_STATE, no knee joints, gnuplot missing, a
// repeated label) and
// std::runtime_error when an output cannot be written.
ReportResult make_walk_report(const ReportOptions& options, std::ostream& progress);

}  // namespace hallux::walk_report
