#include "grf/profile.hpp"

#include <cmath>

#include "grf/error.hpp"
#include "grf/resample.hpp"

namespace hallux::grf {
namespace {

void mean_sd(const std::vector<double>& v, double& mean, double& sd) {
  mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
}

}  // namespace

Profile average(const std::vector<Stance>& stances) {
  if (stances.empty()) throw GrfError("no stances to average; load at least one GRF file with a stance.");
  const std::size_t n = stances.front().vertical.size();
  for (const auto& s : stances)
    if (s.vertical.size() != n || s.fore_aft.size() != n)
      throw GrfError("stance from '" + s.file + "' has " + std::to_string(s.vertical.size()) + " samples, not " +
                     std::to_string(n) + "; load all files with the same --samples.");
  Profile p;
  p.percent = percent_grid(n);
  p.n_stances = stances.size();
  p.vertical_mean.resize(n);
  p.vertical_sd.resize(n);
  p.fore_aft_mean.resize(n);
  p.fore_aft_sd.resize(n);
  std::vector<double> col(stances.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < stances.size(); ++k) col[k] = stances[k].vertical[i];
    mean_sd(col, p.vertical_mean[i], p.vertical_sd[i]);
    for (std::size_t k = 0; k < stances.size(); ++k) col[k] = stances[k].fore_aft[i];
    mean_sd(col, p.fore_aft_mean[i], p.fore_aft_sd[i]);
  }
  for (std::size_t k = 0; k < stances.size(); ++k) col[k] = stances[k].duration();
  mean_sd(col, p.stance_s_mean, p.stance_s_sd);
  return p;
}

}  // namespace hallux::grf
