#pragma once
// PNG plot of an averaged GRF profile, drawn by gnuplot (an external program,
// so the build needs no plotting library).
#include <optional>
#include <string>

#include "grf/profile.hpp"

namespace hallux::fit_toe {

// True if a `gnuplot` executable is on PATH.
bool gnuplot_available();

// Two panels (vertical, fore-aft) with mean +- SD bands and, if given, the
// reference.  Returns an empty string on success, otherwise what went wrong.
std::string plot_profile_png(const std::string& png_path, const grf::Profile& p,
                             const std::optional<grf::Profile>& reference, const std::string& title);

}  // namespace hallux::fit_toe
