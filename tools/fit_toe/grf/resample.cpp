#include "grf/resample.hpp"

#include <algorithm>

namespace hallux::grf {

std::vector<double> percent_grid(std::size_t n) {
  std::vector<double> p(n, 0.0);
  for (std::size_t i = 0; i < n && n > 1; ++i) p[i] = 100.0 * static_cast<double>(i) / static_cast<double>(n - 1);
  return p;
}

std::vector<double> resample_linear(const std::vector<double>& time, const std::vector<double>& y, double t0, double t1,
                                    std::size_t n) {
  std::vector<double> out;
  out.reserve(n);
  for (double p : percent_grid(n)) {
    const double t = t0 + p / 100.0 * (t1 - t0);
    const auto hi = std::lower_bound(time.begin(), time.end(), t);
    if (hi == time.begin()) {
      out.push_back(y.front());
    } else if (hi == time.end()) {
      out.push_back(y.back());
    } else {
      const auto b = static_cast<std::size_t>(hi - time.begin());
      const std::size_t a = b - 1;
      const double w = (t - time[a]) / (time[b] - time[a]);
      out.push_back(y[a] + w * (y[b] - y[a]));
    }
  }
  return out;
}

}  // namespace hallux::grf
