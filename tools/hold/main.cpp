// hallux-hold: holds the robot's first posture in joint space (until the
// whole-body controller exists, and as a baseline).
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>

#include "hallux/cli/number_checks.hpp"
#include "hallux/model/model_files.hpp"
#include "hallux/serve_until_plant_ends.hpp"
#include "hold_node.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  using namespace hallux;
  namespace cli = hallux::cli;
  CLI::App app{
      "hallux-hold: answers each ROBOT_STATE with a JOINT_COMMAND holding the first posture seen\n"
      "(joint PD plus static standing torques). Ends when the plant announces the end of its run,\n"
      "on SIGINT/SIGTERM, or after --idle-timeout s without state (exit 2)."};
  std::string model_name = "toe", lcm_url;
  double idle_timeout = 10.0;
  long long run_id = 0;
  tools::HoldGains gains;
  app.add_option("--model", model_name, "flat, toe, or a URDF path (must match the plant's)")->capture_default_str();
  app.add_option("--lcm-url", lcm_url, "LCM provider URL");
  // The plant takes gains up to 1e5 N m/rad and 1e3 N m s/rad (plant::kMaxKp, kMaxKd).
  app.add_option("--kp-leg", gains.kp_leg, "N m/rad, legs and back")
      ->capture_default_str()
      ->check(cli::InRange(0, 1e5));
  app.add_option("--kd-leg", gains.kd_leg, "N m s/rad, legs and back")
      ->capture_default_str()
      ->check(cli::InRange(0, 1e3));
  app.add_option("--kp-arm", gains.kp_arm, "N m/rad, arms and neck")
      ->capture_default_str()
      ->check(cli::InRange(0, 1e5));
  app.add_option("--kd-arm", gains.kd_arm, "N m s/rad, arms and neck")
      ->capture_default_str()
      ->check(cli::InRange(0, 1e3));
  app.add_option("--idle-timeout", idle_timeout,
                 "wall s without the plant's ROBOT_STATE before giving up on it (exit 2); before any, the s after "
                 "which to say what to check")
      ->capture_default_str()
      ->check(cli::InRange(0.1, 86400.0));
  app.add_option("--run-id", run_id, "answer only this run (hallux-plant --run-id); 0 = the first plant heard")
      ->check(cli::WholeInRange(0, 9007199254740991LL));
  HALLUX_CLI_PARSE(app, argc, argv);
  try {
    const model::RobotModel robot = model::load_urdf(model::resolve_model(model_name));
    lcm::LCM lcm(lcm_url);
    if (!lcm.good()) {
      std::fprintf(stderr, "hallux-hold: cannot open LCM at '%s'\n", lcm_url.c_str());
      return 1;
    }
    tools::HoldNode node(lcm, robot, gains, "ROBOT_STATE", "JOINT_COMMAND", run_id);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const PeerEnd end = serve_until_plant_ends(lcm, node.run(), g_stop, {"hallux-hold", lcm_url, idle_timeout});
    std::fprintf(stderr, "hallux-hold: %s; %lld commands sent\n", to_string(end), node.commands_sent());
    return exit_code(end);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-hold: %s\n", e.what());
    return 1;
  }
}
