#pragma once
// Measured human GRF files (docs/human-grf.md lists them and where they come
// from), for the tests that read them: the folder given to CMake as
// HALLUX_HUMAN_GRF_DIR.  Without it those tests skip with
// HALLUX_SKIP_WITHOUT_HUMAN_GRF().

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace hallux::test {

inline std::filesystem::path human_grf_dir() { return std::filesystem::path(HALLUX_HUMAN_GRF_DIR); }

// The .mot files there, sorted by name.
inline std::vector<std::filesystem::path> human_grf_files() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(human_grf_dir()))
    if (e.path().extension() == ".mot") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hallux::test

#define HALLUX_SKIP_WITHOUT_HUMAN_GRF()                                                                          \
  if (hallux::test::human_grf_dir().empty() || !std::filesystem::is_directory(hallux::test::human_grf_dir()))    \
  GTEST_SKIP() << "no human GRF files (configure with -DHALLUX_HUMAN_GRF_DIR=DIR, the folder of the .mot files " \
                  "listed in docs/human-grf.md)"
