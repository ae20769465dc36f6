// hallux-log-summary: what a recorded run did, in a few lines: how long it ran,
// pelvis height range, CoM travel, weight on the feet, and the
// processes' final status.  Reads the log file directly (no replay).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hallux/cli/number_checks.hpp"
#include "hallux/run_log/run_log.hpp"

using namespace hallux;

int main(int argc, char** argv) {
  CLI::App app{"hallux-log-summary: summarise one LCM log of a hallux run"};
  std::string path, channel = "ROBOT_STATE";
  app.add_option("log", path, "LCM log file")->required();
  app.add_option("--state-channel", channel, "robot state channel")->capture_default_str();
  app.footer(
      "Exit code 0 on success, 1 when the log cannot be read or holds no state (the message says why). "
      "Corrupt events are skipped with a warning.");
  HALLUX_CLI_PARSE(app, argc, argv);

  run_log::Channels channels;
  channels.state = channel;
  run_log::RunLog run;
  try {
    run = run_log::read_run_log(path, run_log::kStates | run_log::kStatuses, channels);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-log-summary: %s\n", e.what());
    return 1;
  }
  for (const std::string& p : run.problems) std::fprintf(stderr, "hallux-log-summary: warning: %s\n", p.c_str());
  if (run.states.empty()) {
    std::fprintf(stderr, "hallux-log-summary: '%s' has no %s messages: was the plant running?\n", path.c_str(),
                 channel.c_str());
    return 1;
  }
  double z_min = 1e9, z_max = -1e9, fz_sum = 0.0;
  for (const auto& s : run.states) {
    z_min = std::min(z_min, s.base_position[2]);
    z_max = std::max(z_max, s.base_position[2]);
    fz_sum += s.foot_wrench[0][2] + s.foot_wrench[1][2] + s.toe_wrench[0][2] + s.toe_wrench[1][2];
  }
  const long long states = static_cast<long long>(run.states.size());
  const robot_state_t &first = run.states.front(), &last = run.states.back();
  std::vector<status_t> ends;
  for (const auto& s : run.statuses)
    if (s.code == "end" || s.level >= status_t::ERROR) ends.push_back(s);
  std::printf("log        %s\nmodel      %s, %d joints\n", path.c_str(), last.model_name.c_str(), last.num_joints);
  std::printf("ticks      %lld states, t = %.3f .. %.3f s\n", states, first.utime * 1e-6, last.utime * 1e-6);
  std::printf("pelvis z   start %.4f m, min %.4f, max %.4f, end %.4f\n", first.base_position[2], z_min, z_max,
              last.base_position[2]);
  std::printf("CoM        start (%.4f, %.4f, %.4f), end (%.4f, %.4f, %.4f) m\n", first.com[0], first.com[1],
              first.com[2], last.com[0], last.com[1], last.com[2]);
  std::printf("ground Fz  mean %.1f N over the run\n", fz_sum / static_cast<double>(states));
  for (const auto& s : ends)
    std::printf("status     %s [%s]: %s\n", s.process.c_str(), s.code.c_str(), s.message.c_str());
  return 0;
}
