#pragma once
// The team's measured human GRF files (../shared/data/human_grf), for the
// tests that read them.  A user's clone has no ../shared: those tests skip
// with HALLUX_SKIP_WITHOUT_HUMAN_GRF().

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace hallux::test {

inline std::filesystem::path human_grf_dir() {
  return std::filesystem::path(HALLUX_SHARED_DIR) / "data" / "human_grf";
}

// The .mot files there, sorted by name.
inline std::vector<std::filesystem::path> human_grf_files() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(human_grf_dir()))
    if (e.path().extension() == ".mot") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hallux::test

#define HALLUX_SKIP_WITHOUT_HUMAN_GRF()                                                        \
  if (!std::filesystem::is_directory(hallux::test::human_grf_dir()))                           \
  GTEST_SKIP() << "shared human GRF data not found at " << hallux::test::human_grf_dir().string() \
               << " (only the team's work tree has shared/; clones skip this test)"
