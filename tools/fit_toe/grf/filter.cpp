#include "grf/filter.hpp"

#include <algorithm>
#include <cmath>

namespace hallux::grf {
namespace {

struct Biquad {
  double b0, b1, b2, a1, a2;
};

// Bilinear transform with pre-warping, so the cutoff lands where asked.
Biquad butterworth2(double fs, double fc) {
  const double k = std::tan(M_PI * fc / fs);
  const double q = std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + q * k + k * k);
  return {k * k * norm, 2 * k * k * norm, k * k * norm, 2 * (k * k - 1) * norm, (1 - q * k + k * k) * norm};
}

// Direct form II transposed, state started at steady state for the first sample.
void run(const Biquad& f, std::vector<double>& y) {
  if (y.empty()) return;
  const double x0 = y.front();
  double z1 = x0 * (1 - f.b0), z2 = x0 * (f.b2 - f.a2);
  for (double& v : y) {
    const double in = v;
    const double out = f.b0 * in + z1;
    z1 = f.b1 * in - f.a1 * out + z2;
    z2 = f.b2 * in - f.a2 * out;
    v = out;
  }
}

}  // namespace

std::vector<double> lowpass_zero_lag(const std::vector<double>& x, double sample_hz, double cutoff_hz) {
  if (cutoff_hz <= 0 || cutoff_hz >= 0.5 * sample_hz || x.size() < 3) return x;
  const Biquad f = butterworth2(sample_hz, cutoff_hz);
  // Pad about three time constants of the filter (at least 6 samples).
  const auto n = x.size();
  const std::size_t pad =
      std::min(n - 1, std::max<std::size_t>(6, static_cast<std::size_t>(3 * sample_hz / cutoff_hz)));
  std::vector<double> y;
  y.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) y.push_back(2 * x.front() - x[i]);
  y.insert(y.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= pad; ++i) y.push_back(2 * x.back() - x[n - 1 - i]);
  run(f, y);
  std::reverse(y.begin(), y.end());
  run(f, y);
  std::reverse(y.begin(), y.end());
  return {y.begin() + static_cast<long>(pad), y.begin() + static_cast<long>(pad + n)};
}

}  // namespace hallux::grf
