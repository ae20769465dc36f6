#pragma once
// Helpers for the walk tests: run tools/hallux, read files.

#include <sys/wait.h>
#include <unistd.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "hallux/status_t.hpp"

namespace hallux::test {

namespace fs = std::filesystem;

// A fresh directory for one test's files.
inline fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hallux-walk-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command; returns (exit code, stdout + stderr).
inline std::pair<int, std::string> run_command(const std::string& cmd) {
  std::string out;
  FILE* pipe = ::popen((cmd + " 2>&1").c_str(), "r");
  char buf[512];
  while (pipe && std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int rc = pipe ? ::pclose(pipe) : -1;
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, out};
}

// tools/hallux with the built programs, a private namespace and quiet processes.
// States are re-sent only after 1 s without an answer: loopback drops
// nothing, and a re-sent state changes nothing (network_test.cpp shows it
// under loss) but adds traffic on a busy machine.
inline std::string launcher(const std::string& model, double duration, const fs::path& dir,
                            const std::string& plant_args, const std::string& extra = "") {
  return std::string(HALLUX_SOURCE_DIR) + "/tools/hallux --bin " + HALLUX_BINARY_DIR + "/bin --model " + model +
         " --duration " + std::to_string(duration) + " --log-dir " + dir.string() + " --log-name run.lcmlog " + extra +
         " --plant-args '--quiet --resend-after 1 " + plant_args + "' plant planner controller";
}

// The plant's "end" STATUS message in a log ("" when there is none).
inline std::string plant_end_message(const std::string& log_path) {
  lcm::LogFile log(log_path, "r");
  std::string message;
  while (log.good()) {
    const lcm::LogEvent* e = log.readNextEvent();
    if (!e) break;
    if (e->channel != "STATUS") continue;
    status_t s;
    if (s.decode(e->data, 0, e->datalen) > 0 && s.process == "hallux-plant" && s.code == "end") message = s.message;
  }
  return message;
}

}  // namespace hallux::test
