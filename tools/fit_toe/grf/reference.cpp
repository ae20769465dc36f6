#include "grf/reference.hpp"

#include <algorithm>
#include <cmath>

#include "grf/resample.hpp"

namespace hallux::grf {

// Source of every number: docs/human-grf.md, typical walking at 1.0-1.5 m/s
// ("Typical normal walking, 1.0-1.5 m/s", 25 stances measured from the shared
// files; means).  The literature rows of section 2 (Perry, Winter: peaks
// 1.1-1.2 BW, valley 0.75-0.8 BW, shear ~0.2 BW) agree but were not checked
// against the texts, so they are not used.
//  - 0 % and 100 %: contact and toe-off, force 0 by definition of stance.
//  - F1 1.10 BW @ 25 %, valley 0.75 BW @ 48 %, F2 1.17 BW @ 78 %.
const std::vector<Knot>& reference_vertical_knots() {
  static const std::vector<Knot> k = {{0, 0.0}, {25, 1.10}, {48, 0.75}, {78, 1.17}, {100, 0.0}};
  return k;
}

//  - peak braking -0.18 BW @ 18 %, braking->propulsion crossover @ 56 %,
//    peak propulsive 0.20 BW @ 87 % (same table 1a).
const std::vector<Knot>& reference_fore_aft_knots() {
  static const std::vector<Knot> k = {{0, 0.0}, {18, -0.18}, {56, 0.0}, {87, 0.20}, {100, 0.0}};
  return k;
}

namespace {

// Fritsch-Carlson slopes: zero where the data turn (so extremes stay at knots),
// weighted harmonic mean of neighbouring secants elsewhere.
std::vector<double> slopes(const std::vector<Knot>& k) {
  const std::size_t n = k.size();
  std::vector<double> h(n - 1), d(n - 1), m(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = k[i + 1].percent - k[i].percent;
    d[i] = (k[i + 1].bw - k[i].bw) / h[i];
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (d[i - 1] * d[i] <= 0) continue;
    const double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
    m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
  }
  // Ends: the one-sided three-point estimate, kept from changing sign or
  // overshooting (the usual shape-preserving end rule).
  auto end = [](double h0, double h1, double d0, double d1) {
    double s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (s * d0 <= 0) return 0.0;
    if (d0 * d1 <= 0 && std::fabs(s) > 3 * std::fabs(d0)) return 3 * d0;
    return s;
  };
  if (n > 2) {
    m[0] = end(h[0], h[1], d[0], d[1]);
    m[n - 1] = end(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
  } else {
    m[0] = m[1] = d[0];
  }
  return m;
}

}  // namespace

double monotone_cubic(const std::vector<Knot>& k, double x) {
  const auto m = slopes(k);
  x = std::clamp(x, k.front().percent, k.back().percent);
  std::size_t i = 0;
  while (i + 2 < k.size() && x > k[i + 1].percent) ++i;
  const double h = k[i + 1].percent - k[i].percent;
  const double t = (x - k[i].percent) / h;
  const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t);
  const double h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
  return h00 * k[i].bw + h10 * h * m[i] + h01 * k[i + 1].bw + h11 * h * m[i + 1];
}

Profile reference_normal_walking(std::size_t samples) {
  Profile p;
  p.percent = percent_grid(samples);
  for (double x : p.percent) {
    p.vertical_mean.push_back(monotone_cubic(reference_vertical_knots(), x));
    p.fore_aft_mean.push_back(monotone_cubic(reference_fore_aft_knots(), x));
  }
  p.vertical_sd.assign(samples, 0.0);
  p.fore_aft_sd.assign(samples, 0.0);
  // Stance duration 0.66 +- 0.07 s, same table 1a.
  p.stance_s_mean = 0.66;
  p.stance_s_sd = 0.07;
  return p;
}

}  // namespace hallux::grf
