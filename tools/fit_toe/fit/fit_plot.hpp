#pragma once
// Human vs robot stance profiles (vertical and fore-aft) as a PNG, drawn by
// gnuplot like the other hallux plots; the script stays beside the PNG.
#include <string>
#include <vector>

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

}  // namespace hallux::fit_toe
