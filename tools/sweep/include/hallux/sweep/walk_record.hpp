#pragma once
// What one walk of a sweep measured, as a result file of `key = value`
// lines (hallux-sweep-walk writes it, --collect reads it back): which walk
// it was, then every metric.  Written to a temporary name and renamed, so a
// walk that was cut short leaves no result and is run again on resume.

#include <string>
#include <vector>

#include "hallux/sweep/sweep_grid.hpp"
#include "hallux/walk/walk_result.hpp"
#include "hallux/walk_report/walk_metrics.hpp"

namespace hallux::sweep {

struct MetricInfo {
  const char* name;
  const char* unit;
  const char* meaning;
};
// Every metric of a record, in results.csv's column order.
const std::vector<MetricInfo>& metric_list();

struct WalkRecord {
  WalkSpec walk;
  std::vector<std::string> values;                            // one text per metric_list() entry; "" when undefined
  const std::string& value(const std::string& metric) const;  // throws SweepError for an unknown metric
  double number(const std::string& metric) const;             // NaN when undefined
};

// The record of a walk that ended as `result`, whose log gave `metrics`
// (hallux-walk-report's numbers, taken as they are).
WalkRecord make_record(const WalkSpec& walk, const walk::WalkResult& result, const walk_report::WalkMetrics& metrics);

// Throws SweepError naming the path (and line) on failure.
void write_record(const WalkRecord& r, const std::string& path);
WalkRecord read_record(const std::string& path);

}  // namespace hallux::sweep
