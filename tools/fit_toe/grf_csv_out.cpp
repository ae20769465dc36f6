#include "grf_csv_out.hpp"

#include <fstream>

namespace hallux::fit_toe {

bool write_profile_csv(const std::string& path, const grf::Profile& p, const std::optional<grf::Profile>& ref) {
  std::ofstream out(path);
  if (!out) return false;
  out << "# hallux-grf-profile: " << p.n_stances << " stances, stance " << p.stance_s_mean << " +- " << p.stance_s_sd
      << " s; forces in body weights, hallux frame "
      << "(x forward, z up), + fore-aft = propulsive\n";
  out << "percent,vertical_mean_bw,vertical_sd_bw,fore_aft_mean_bw,fore_aft_sd_bw";
  if (ref) out << ",ref_vertical_bw,ref_fore_aft_bw";
  out << "\n";
  for (std::size_t i = 0; i < p.percent.size(); ++i) {
    out << p.percent[i] << ',' << p.vertical_mean[i] << ',' << p.vertical_sd[i] << ',' << p.fore_aft_mean[i] << ','
        << p.fore_aft_sd[i];
    if (ref && i < ref->percent.size()) out << ',' << ref->vertical_mean[i] << ',' << ref->fore_aft_mean[i];
    out << "\n";
  }
  return static_cast<bool>(out);
}

}  // namespace hallux::fit_toe
