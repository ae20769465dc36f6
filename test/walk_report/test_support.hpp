#pragma once
// Shared by the walk-report tests: synthetic logs in a per-process temp dir.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "hallux/walk_report/model_run.hpp"
#include "synthetic_walk.hpp"

namespace hallux::walk_report::test {

// Everything a test process writes goes under one directory, removed when
// the process ends (unless HALLUX_KEEP_TEST_FILES is set, to look at it).
inline std::filesystem::path temp_root() {
  struct Root {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("hallux-walk-report-test-" + std::to_string(::getpid()));
    ~Root() {
      std::error_code ec;
      if (!std::getenv("HALLUX_KEEP_TEST_FILES")) std::filesystem::remove_all(path, ec);
    }
  };
  static const Root root;
  return root.path;
}

inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = temp_root() / name;
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string synthetic_log(const std::string& name, const SyntheticWalk& walk) {
  return write_synthetic_log((temp_dir("logs") / (name + ".lcmlog")).string(), walk);
}

inline ModelRun analyse_synthetic(const std::string& name, const SyntheticWalk& walk) {
  return analyse_log(walk.toes ? "toe" : "flat", synthetic_log(name, walk), MetricOptions{},
                     walk.toes ? "--toe" : "--flat");
}

}  // namespace hallux::walk_report::test
