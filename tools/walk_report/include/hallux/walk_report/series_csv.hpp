// walk-<model>.csv: one row per tick of a series.  Absent values (no toe
// joint, no JOINT_COMMAND or WALKING_PLAN for that tick) are empty fields.
#pragma once

#include <string>
#include <vector>

#include "hallux/walk_report/walk_series.hpp"

namespace hallux::walk_report {

// Column names, in file order (t first).
std::vector<std::string> series_columns();

// 1-based column number of `name` (what gnuplot's `using` takes); throws
// std::logic_error for an unknown name.
int series_column(const std::string& name);

// Throws std::runtime_error naming the file if it cannot be written.
void write_series_csv(const std::string& path, const WalkSeries& w);

}  // namespace hallux::walk_report
