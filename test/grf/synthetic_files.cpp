#include "synthetic_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace hallux::grf::test {
namespace {

constexpr double kG = 9.81;

std::string tmp_path(const std::string& name) { return ::testing::TempDir() + "hallux_grf_" + name; }

}  // namespace

double synthetic_vertical(const Synthetic& s, double t) {
  for (const auto& st : s.stances)
    if (t > st.t0 && t < st.t0 + st.duration)
      return st.peak_bw * s.mass_kg * kG * std::sin(M_PI * (t - st.t0) / st.duration);
  return 0.0;
}

double synthetic_fore_aft(const Synthetic& s, double t) {
  for (const auto& st : s.stances)
    if (t > st.t0 && t < st.t0 + st.duration)
      return -st.fore_aft_bw * s.mass_kg * kG * std::sin(2 * M_PI * (t - st.t0) / st.duration);
  return 0.0;
}

double above_threshold(double duration, double peak_n, double threshold_n) {
  return duration - 2 * duration / M_PI * std::asin(threshold_n / peak_n);
}

std::string write_csv(const std::string& name, const Synthetic& s, const std::vector<std::string>& header) {
  const std::string path = tmp_path(name);
  std::ofstream out(path);
  out.precision(10);
  for (const auto& h : header) out << "# " << h << "\n";
  out << "time,fx,fy,fz\n";
  const auto n = static_cast<int>(std::lround(s.length_s * s.rate_hz));
  for (int i = 0; i <= n; ++i) {
    const double t = i / s.rate_hz;
    out << t << ',' << synthetic_fore_aft(s, t) << ",0," << synthetic_vertical(s, t) << "\n";
  }
  return path;
}

std::string write_mot(const std::string& name, const Synthetic& s, const std::vector<std::string>& header) {
  const std::string path = tmp_path(name);
  std::ofstream out(path);
  out.precision(10);
  const auto n = static_cast<int>(std::lround(s.length_s * s.rate_hz));
  out << "synthetic_grf\nversion=1\nnRows=" << n + 1 << "\nnColumns=7\ninDegrees=no\n";
  for (const auto& h : header) out << h << "\n";
  out << "endheader\n";
  out << "time\tground_force_r_vx\tground_force_r_vy\tground_force_r_vz\t"
         "ground_force_l_vx\tground_force_l_vy\tground_force_l_vz\n";
  for (int i = 0; i <= n; ++i) {
    const double t = i / s.rate_hz;
    out << t << '\t' << synthetic_fore_aft(s, t) << '\t' << synthetic_vertical(s, t) << '\t' << 0.0 << "\t0\t0\t0\n";
  }
  return path;
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = tmp_path(name);
  std::ofstream(path) << text;
  return path;
}

}  // namespace hallux::grf::test
