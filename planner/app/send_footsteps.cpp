// hallux-send-footsteps FILE: publishes the footsteps of FILE (format in
// hallux/planner/footstep_file.hpp) once as a footstep_plan_t, so a person can
// steer a running hallux-planner.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cstdio>

#include "hallux/cli/number_checks.hpp"
#include "hallux/planner/footstep_file.hpp"
#include "hallux/planner/messages.hpp"

int main(int argc, char** argv) {
  using namespace hallux;
  namespace cli = hallux::cli;
  CLI::App app{
      "hallux-send-footsteps: publish a footstep file on FOOTSTEP_PLAN.\n"
      "File lines: 'replace = true|false', 'left|right x y [yaw_deg [swing_height swing_time transfer_time]]'."};
  std::string file, lcm_url, channel = "FOOTSTEP_PLAN";
  planner::GaitParameters defaults;
  long long run_id = 0;
  app.add_option("FILE", file, "footstep file")->required();
  app.add_option("--lcm-url", lcm_url, "LCM provider URL");
  app.add_option("--channel", channel, "channel")->capture_default_str();
  app.add_option("--swing-height", defaults.swing_height, "m, for steps that do not give it")
      ->capture_default_str()
      ->check(cli::InRange(0.0, 0.5));
  app.add_option("--swing-time", defaults.swing_time, "s, for steps that do not give it")
      ->capture_default_str()
      ->check(cli::InRange(0.05, 20.0));
  app.add_option("--transfer-time", defaults.transfer_time, "s, for steps that do not give it")
      ->capture_default_str()
      ->check(cli::InRange(0.05, 20.0));
  app.add_option("--run-id", run_id, "for the planner of this run only (hallux-plant prints it); 0 = every planner")
      ->check(cli::WholeInRange(0, 9007199254740991LL));
  HALLUX_CLI_PARSE(app, argc, argv);
  try {
    const planner::FootstepList list = planner::read_footstep_file(file, defaults);
    lcm::LCM lcm(lcm_url);
    if (!lcm.good()) {
      std::fprintf(stderr, "hallux-send-footsteps: cannot open LCM at '%s'\n", lcm_url.c_str());
      return 1;
    }
    footstep_plan_t msg = planner::to_message(list.steps, list.replace, 0);
    msg.run_id = run_id;
    const std::string error = planner::check_footstep_plan(msg);
    if (!error.empty()) throw planner::ConfigError(file + ": " + error);
    lcm.publish(channel, &msg);
    std::printf("sent %d footsteps on %s (%s)\n", msg.num_steps, channel.c_str(), list.replace ? "replace" : "append");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-send-footsteps: %s\n", e.what());
    return 1;
  }
}
