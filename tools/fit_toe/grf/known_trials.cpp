#include "grf/known_trials.hpp"

#include <regex>

namespace hallux::grf {
namespace {

std::string stem(const std::string& path) {
  auto s = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  const auto dot = s.find_last_of('.');
  return dot == std::string::npos ? s : s.substr(0, dot);
}

struct Subject {
  const char* id;
  double mass_kg;
};

// Schreiber & Moissenet 2019, data/anthropometrics.csv of aaronsfox/zmp-opensim
// (as listed per file in docs/human-grf.md).
constexpr Subject kSchreiber[] = {
    {"2014001", 67.0}, {"2014007", 65.0}, {"2014014", 92.0}, {"2014015", 67.0},
    {"2014022", 59.8}, {"2015026", 51.5}, {"2015032", 50.8}, {"2015035", 81.5},
};

struct PlateFeet {
  const char* trial;
  Foot plate1, plate2;
};

// From each trial's <trial>_grf.xml in the same repository (docs/human-grf.md).
constexpr Foot L = Foot::left, R = Foot::right;
constexpr PlateFeet kSchreiberPlates[] = {
    {"2014001_C4_05", L, R}, {"2014001_C5_01", L, R}, {"2014007_C4_04", L, R}, {"2014007_C5_04", R, L},
    {"2014014_C4_05", R, L}, {"2014014_C5_04", R, L}, {"2014015_C4_04", L, R}, {"2014015_C5_03", L, R},
    {"2014022_C4_04", R, L}, {"2014022_C5_02", L, R}, {"2015026_C4_04", L, R}, {"2015026_C5_03", L, R},
    {"2015032_C4_03", R, L}, {"2015032_C5_01", L, R}, {"2015035_C4_03", L, R}, {"2015035_C5_03", L, R},
};

}  // namespace

std::optional<KnownTrial> find_known_trial(const std::string& path) {
  const std::string s = stem(path);
  // OpenSim Gait2354 example subject01 (72.6 kg in subject01_Setup_Scale.xml).
  if (s == "opensim_gait2354_subject01_walk1_grf" || s == "subject01_walk1_grf")
    return KnownTrial{72.6, "subject01_Setup_Scale.xml of the OpenSim Gait2354 example", {}};
  // Rajagopal example (loaded-walking subject 11): scale_setup_walk_scaleOnly.xml.
  if (s == "loadedwalking_subject11_noload_free_trial03_grf")
    return KnownTrial{85.0668, "scale_setup_walk_scaleOnly.xml of the OpenSim Rajagopal example", {}};
  // Subject 05: no setup file states a mass; sum of body masses of its model
  // Rajagopal2016_subject05_v30516.osim (BW from GRF agrees within 0.3 %).
  if (s == "loadedwalking_subject05_noload_free_trial03_grf")
    return KnownTrial{112.43, "sum of body masses in Rajagopal2016_subject05_v30516.osim", {}};

  static const std::regex schreiber(R"((?:schreiber2019_)?((\d{7})_C\d_\d\d)_grf)");
  std::smatch m;
  if (std::regex_match(s, m, schreiber))
    for (const auto& subj : kSchreiber)
      if (m[2] == subj.id) {
        KnownTrial k{subj.mass_kg, "Schreiber & Moissenet 2019 anthropometrics.csv", {}};
        for (const auto& p : kSchreiberPlates)
          if (m[1] == p.trial) k.plate_feet = {p.plate1, p.plate2};
        return k;
      }
  return std::nullopt;
}

}  // namespace hallux::grf
