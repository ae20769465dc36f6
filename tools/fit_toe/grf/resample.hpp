#pragma once
// Linear interpolation of a sampled signal onto a fixed 0-100 % stance grid.
#include <cstddef>
#include <vector>

namespace hallux::grf {

// n points 0, 100/(n-1), ..., 100.
std::vector<double> percent_grid(std::size_t n);

// y(t) sampled at `time` (increasing), evaluated at t0 + p/100 (t1 - t0) for
// each p of percent_grid(n).  Points outside the samples take the end value.
std::vector<double> resample_linear(const std::vector<double>& time, const std::vector<double>& y, double t0, double t1,
                                    std::size_t n);

}  // namespace hallux::grf
