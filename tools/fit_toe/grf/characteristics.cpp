#include "grf/characteristics.hpp"

#include <cstddef>

namespace hallux::grf {
namespace {

// Index of the extreme of y over samples whose percent lies in [lo, hi].
std::size_t extreme(const std::vector<double>& pct, const std::vector<double>& y, double lo, double hi, bool want_max) {
  std::size_t best = 0;
  bool found = false;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (pct[i] < lo || pct[i] > hi) continue;
    if (!found || (want_max ? y[i] > y[best] : y[i] < y[best])) best = i;
    found = true;
  }
  return best;
}

}  // namespace

Characteristics characteristics(const std::vector<double>& pct, const std::vector<double>& vz,
                                const std::vector<double>& vx) {
  Characteristics c;
  const std::size_t i1 = extreme(pct, vz, 0, 50, true);
  const std::size_t i2 = extreme(pct, vz, 50, 100, true);
  const std::size_t iv = extreme(pct, vz, pct[i1], pct[i2], false);
  const std::size_t ib = extreme(pct, vx, 0, 60, false);
  const std::size_t ip = extreme(pct, vx, 40, 100, true);
  c.f1 = {vz[i1], pct[i1]};
  c.f2 = {vz[i2], pct[i2]};
  c.valley = {vz[iv], pct[iv]};
  c.braking = {vx[ib], pct[ib]};
  c.propulsive = {vx[ip], pct[ip]};
  // Last sign change from <0 to >=0 between the braking and propulsive peaks,
  // interpolated between grid points.
  c.crossover_percent = pct[ib];
  for (std::size_t i = ib; i + 1 <= ip && i + 1 < vx.size(); ++i)
    if (vx[i] < 0 && vx[i + 1] >= 0)
      c.crossover_percent = pct[i] + (0 - vx[i]) / (vx[i + 1] - vx[i]) * (pct[i + 1] - pct[i]);
  return c;
}

}  // namespace hallux::grf
