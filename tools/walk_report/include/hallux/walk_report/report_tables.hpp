// The comparison table: report.csv (one row per model, for scripts) and
// report.md (models side by side, the definitions, per-step values, figures).
#pragma once

#include <string>
#include <vector>

#include "hallux/walk_report/model_run.hpp"

namespace hallux::walk_report {

// Throw std::runtime_error naming the file if it cannot be written.
void write_report_csv(const std::string& path, const std::vector<ModelRun>& runs);

// `figures`: PNG file names (relative to the report) with a caption each;
// `notes`: lines such as figures that were not drawn and why.
struct Figure {
  std::string file, caption;
};
void write_report_md(const std::string& path, const std::vector<ModelRun>& runs, const MetricOptions& options,
                     const std::vector<Figure>& figures, const std::vector<std::string>& notes);

}  // namespace hallux::walk_report
