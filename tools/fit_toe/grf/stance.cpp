#include "grf/stance.hpp"

#include <algorithm>

namespace hallux::grf {
namespace {

// Time where the force crosses the threshold between samples a and b.
double crossing(const std::vector<double>& t, const std::vector<double>& f, std::size_t a, std::size_t b, double thr) {
  const double df = f[b] - f[a];
  if (df == 0) return t[a];
  return t[a] + (thr - f[a]) / df * (t[b] - t[a]);
}

}  // namespace

StanceSearch find_stances(const std::vector<double>& time, const std::vector<double>& vertical,
                          const StanceOptions& opt) {
  StanceSearch out;
  const std::size_t n = std::min(time.size(), vertical.size());
  for (std::size_t i = 0; i < n; ++i) out.max_force_n = std::max(out.max_force_n, vertical[i]);
  std::size_t i = 0;
  while (i < n) {
    if (vertical[i] <= opt.threshold_n) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < n && vertical[j + 1] > opt.threshold_n) ++j;
    if (i == 0 || j + 1 >= n) {
      ++out.partial;
    } else {
      StanceWindow w{i, j, crossing(time, vertical, i - 1, i, opt.threshold_n),
                     crossing(time, vertical, j, j + 1, opt.threshold_n)};
      if (w.duration() >= opt.min_duration_s && w.duration() <= opt.max_duration_s)
        out.stances.push_back(w);
      else
        ++out.out_of_range;
    }
    i = j + 1;
  }
  return out;
}

}  // namespace hallux::grf
