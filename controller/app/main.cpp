// hallux-controller: the walking controller (walking layer over the
// whole-body momentum QP) on the LCM bus.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>

#include "hallux/cli/number_checks.hpp"
#include "hallux/controller/controller_cli.hpp"
#include "hallux/controller/controller_node.hpp"
#include "hallux/model/model_files.hpp"
#include "hallux/serve_until_plant_ends.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  using namespace hallux;
  namespace cli = hallux::cli;
  CLI::App app{
      "hallux-controller: momentum-based whole-body QP controller (Atlas v3, flat or toe feet).\n"
      "Answers each ROBOT_STATE(k) with JOINT_COMMAND(k) (torques from inverse dynamics; a joint PD\n"
      "hold if the QP fails, reported on STATUS); takes the ICP reference from the WALKING_PLAN the state\n"
      "names, else balances over the middle of the feet. The toe spring is the plant's, read from\n"
      "ROBOT_STATE. Ends when the plant ends its run (exit 0), on SIGINT/SIGTERM (0), or when the plant\n"
      "has been silent for --idle-timeout s (exit 2)."};
  std::string model_name = "toe", lcm_url;
  double idle_timeout = 10.0;
  long long run_id = 0;
  controller::ControllerCli controller_cli;
  controller::ControllerNodeOptions n;
  app.add_option("--model", model_name, "flat, toe, or a URDF path (must match the plant's)")->capture_default_str();
  app.add_option("--lcm-url", lcm_url, "LCM provider URL");
  app.add_option("--idle-timeout", idle_timeout,
                 "wall s without the plant's ROBOT_STATE before giving up on it (exit 2); before any, the s after "
                 "which to say what to check")
      ->capture_default_str()
      ->check(cli::InRange(0.1, 86400.0));
  app.add_option("--run-id", run_id, "answer only this run (hallux-plant --run-id); 0 = the first plant heard")
      ->check(cli::WholeInRange(0, 9007199254740991LL));
  app.add_option("--status-every", n.status_every, "ticks between STATUS messages")->capture_default_str();
  controller::add_controller_options(app, controller_cli);
  HALLUX_CLI_PARSE(app, argc, argv);
  n.run_id = run_id;
  try {
    if (controller::finish_controller_options(controller_cli)) return 0;
    const model::RobotModel robot = model::load_urdf(model::resolve_model(model_name));
    lcm::LCM lcm(lcm_url);
    if (!lcm.good()) {
      std::fprintf(stderr, "hallux-controller: cannot open LCM at '%s'\n", lcm_url.c_str());
      return 1;
    }
    controller::WalkingController controller(robot, controller_cli.parameters);
    controller::ControllerNode node(lcm, controller, n);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const PeerEnd end = serve_until_plant_ends(lcm, node.run(), g_stop, {"hallux-controller", lcm_url, idle_timeout});
    std::fprintf(stderr,
                 "hallux-controller: %s; %lld commands sent, %lld QP fallbacks, %lld states waited for their plan\n",
                 to_string(end), node.commands_sent(), node.fallbacks(), node.plans_waited_for());
    return exit_code(end);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-controller: %s\n", e.what());
    return 1;
  }
}
