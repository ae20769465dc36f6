#pragma once
// report.md's stance parts: one row per clean stance, and the definitions.
#include <ostream>

#include "hallux/walk_report/model_run.hpp"
#include "hallux/walk_report/walk_metrics.hpp"

namespace hallux::walk_report {

void write_stance_section(std::ostream& md, const ModelRun& run);
void write_stance_definitions(std::ostream& md, const MetricOptions& options);

}  // namespace hallux::walk_report
