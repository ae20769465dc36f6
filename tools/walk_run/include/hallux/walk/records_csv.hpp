#pragma once
// Per-tick records as CSV (one header line, one row per tick), for plots and
// the toe fit: t, support, contact flags, both feet's wrenches (sole, toe link).

#include <ostream>
#include <string>
#include <vector>

#include "hallux/walk/walk_result.hpp"

namespace hallux::walk {

void write_records_csv(const std::vector<TickRecord>& records, std::ostream& out);
// Throws std::runtime_error naming the path when it cannot be written.
void write_records_csv_file(const std::vector<TickRecord>& records, const std::string& path);

}  // namespace hallux::walk
