#pragma once
// A built-in "normal human walking" stance profile (1.0-1.5 m/s), for fitting
// when no data files are at hand and as a sanity target.
#include <cstddef>
#include <vector>

#include "grf/profile.hpp"

namespace hallux::grf {

struct Knot {
  double percent;  // % stance
  double bw;       // force / body weight
};

// The knots the reference passes through (documented in reference.cpp).
const std::vector<Knot>& reference_vertical_knots();
const std::vector<Knot>& reference_fore_aft_knots();

// Shape-preserving (monotone piecewise cubic, Fritsch-Carlson) curve through
// the knots, so each extreme sits exactly on its knot with no overshoot.
// SD is left at 0 (the knots' SDs describe stance-to-stance spread, not a
// curve); n_stances = 0 marks it as not measured.
Profile reference_normal_walking(std::size_t samples = 101);

// The same interpolant, for any x in [0, 100].
double monotone_cubic(const std::vector<Knot>& knots, double percent);

}  // namespace hallux::grf
