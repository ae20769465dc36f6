// One analysed log: its series and the numbers computed from it.
#pragma once

#include <string>
#include <vector>

#include "hallux/walk_report/walk_metrics.hpp"
#include "hallux/walk_report/walk_series.hpp"

namespace hallux::walk_report {

struct ModelRun {
  std::string label;  // "toe", "flat" or an --extra label: names the files and the table column
  WalkSeries series;
  WalkMetrics metrics;
  std::vector<std::string> log_problems;  // what did not read cleanly (run_log::RunLog::problems)
};

// Reads and analyses one log; throws InputError (missing file, no
// ROBOT_STATE, no knee joints) with a message naming the problem and the
// option that gave the log (`option`, e.g. "--toe").
ModelRun analyse_log(const std::string& label, const std::string& path, const MetricOptions& options,
                     const std::string& option);

}  // namespace hallux::walk_report
