#include "hallux/view/human_band.hpp"

#include "grf/error.hpp"
#include "grf/load.hpp"
#include "grf/reference.hpp"
#include "hallux/view/view_error.hpp"

namespace hallux::view {

HumanBand load_human_band(const std::vector<std::string>& files) {
  HumanBand band;
  if (files.empty()) {
    band.profile = grf::reference_normal_walking();
    band.description = "human normal walking, 1.0-1.5 m/s (built-in reference curve, hallux_grf)";
    return band;
  }
  std::vector<grf::Stance> stances;
  try {
    for (const std::string& f : files) {
      const grf::GrfTrial trial = grf::load_grf(f);
      stances.insert(stances.end(), trial.stances.begin(), trial.stances.end());
    }
    band.profile = grf::average(stances);
  } catch (const grf::GrfError& e) {
    throw ViewError(std::string("--human-grf: ") + e.what());
  }
  band.has_spread = stances.size() > 1;
  band.description = "human, mean +- SD of " + std::to_string(stances.size()) + " stances from " +
                     std::to_string(files.size()) + " file(s)";
  return band;
}

}  // namespace hallux::view
