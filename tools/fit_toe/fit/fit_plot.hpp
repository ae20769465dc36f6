#pragma once
// Human vs robot stance profiles (vertical and fore-aft) and the fit's cost
// curve as PNGs, drawn by gnuplot like the other hallux plots; each script
// stays beside its PNG.
#include <optional>
#include <string>
#include <vector>

#include "fit/fit.hpp"
#include "fit/identifiability.hpp"
#include "grf/profile.hpp"

namespace hallux::fit_toe {

struct Curve {
  std::string title;
  grf::Profile profile;  // must be on the human profile's grid; empty = not drawn
  std::string colour;    // gnuplot rgb, e.g. "#d62728"
  int dash = 1;          // gnuplot dt
};

// Returns an empty string on success, otherwise what went wrong.
std::string plot_fit_png(const std::string& png_path, const grf::Profile& human, const std::vector<Curve>& robot,
                         const std::string& title);

// The scan's cost against the stiffness (log axis), the fitted point, the
// cost a bound must reach for the fit to pin k, and people's scaled range.
std::string plot_cost_png(const std::string& png_path, const FitResult& fit, const std::optional<Identifiability>& id);

}  // namespace hallux::fit_toe
