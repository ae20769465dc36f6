// hallux-walk-report as a function: logs in, CSVs, figures and the table out.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "hallux/walk_report/model_run.hpp"

namespace hallux::walk_report {

struct ReportOptions {
  std::string toe_log, flat_log;  // at least one
  std::string out_dir;            // created if missing
  MetricOptions metrics;
  bool plots = true;
};

struct ReportResult {
  std::vector<ModelRun> runs;
  std::vector<std::string> files;  // everything written, full paths
};

// Progress lines go to `progress`.  Throws InputError for bad input (no log
// given, missing file, no ROBOT_STATE, no knee joints, gnuplot missing) and
// std::runtime_error when an output cannot be written.
ReportResult make_walk_report(const ReportOptions& options, std::ostream& progress);

}  // namespace hallux::walk_report
