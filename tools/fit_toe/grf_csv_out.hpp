#pragma once
// The averaged profile as CSV (hallux-grf-profile's machine-readable output).
#include <optional>
#include <string>

#include "grf/profile.hpp"

namespace hallux::fit_toe {

// Columns: percent, vertical_mean_bw, vertical_sd_bw, fore_aft_mean_bw,
// fore_aft_sd_bw, and with a reference also ref_vertical_bw, ref_fore_aft_bw.
// Returns false (errno set) if the file cannot be written.
bool write_profile_csv(const std::string& path, const grf::Profile& p, const std::optional<grf::Profile>& reference);

}  // namespace hallux::fit_toe
