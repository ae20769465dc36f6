#include "fit/residual.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hallux::fit_toe {

Eigen::VectorXd residuals(const Simulation& sim, const grf::Profile& human, const ResidualOptions& o) {
  const std::size_t n = human.percent.size();
  Eigen::VectorXd r(2 * n);
  const double scale = 1.0 / std::sqrt(static_cast<double>(n));
  if (!sim.walked) {
    const double missed = sim.stop_time > 0 ? std::clamp(1.0 - sim.end_time / sim.stop_time, 0.0, 1.0) : 1.0;
    const double e = o.fall_penalty * (1.0 + missed) * scale;
    r.head(n).setConstant(o.w_vertical * e);
    r.tail(n).setConstant(o.w_fore_aft * e);
    return r;
  }
  if (sim.profile.percent.size() != n)
    throw std::invalid_argument("robot profile has " + std::to_string(sim.profile.percent.size()) +
                                " samples, the human reference " + std::to_string(n) + "; use the same --samples");
  for (std::size_t i = 0; i < n; ++i) {
    r[static_cast<Eigen::Index>(i)] = o.w_vertical * (sim.profile.vertical_mean[i] - human.vertical_mean[i]) * scale;
    r[static_cast<Eigen::Index>(n + i)] =
        o.w_fore_aft * (sim.profile.fore_aft_mean[i] - human.fore_aft_mean[i]) * scale;
  }
  return r;
}

}  // namespace hallux::fit_toe
