// hallux-controller: the walking controller (walking layer over the
// whole-body momentum QP) on the LCM bus.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>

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
  CLI::App app{
      "hallux-controller: momentum-based whole-body QP controller (Atlas v3, flat or toe feet).\n"
      "Answers each ROBOT_STATE(k) with JOINT_COMMAND(k) (torques from inverse dynamics; a joint PD\n"
      "hold if the QP fails, reported on STATUS); takes the ICP reference from WALKING_PLAN when one\n"
      "arrives, else balances over the middle of the feet. The toe spring is the plant's, read from\n"
      "ROBOT_STATE. Ends when the plant ends its run, on SIGINT/SIGTERM, or after --idle-timeout s\n"
      "without state."};
  std::string model_name = "toe", lcm_url;
  double idle_timeout = 10.0;
  controller::ControllerCli cli;
  controller::ControllerNodeOptions n;
  app.add_option("--model", model_name, "flat, toe, or a URDF path (must match the plant's)")->capture_default_str();
  app.add_option("--lcm-url", lcm_url, "LCM provider URL");
  app.add_option("--idle-timeout", idle_timeout, "s without ROBOT_STATE before exiting")->capture_default_str();
  app.add_option("--status-every", n.status_every, "ticks between STATUS messages")->capture_default_str();
  controller::add_controller_options(app, cli);
  CLI11_PARSE(app, argc, argv);
  try {
    if (controller::finish_controller_options(cli)) return 0;
    const model::RobotModel robot = model::load_urdf(model::resolve_model(model_name));
    lcm::LCM lcm(lcm_url);
    if (!lcm.good()) {
      std::fprintf(stderr, "hallux-controller: cannot open LCM at '%s'\n", lcm_url.c_str());
      return 1;
    }
    controller::WalkingController controller(robot, cli.parameters);
    controller::ControllerNode node(lcm, controller, n);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    serve_until_plant_ends(lcm, node, [&node] { return node.commands_sent(); }, g_stop, idle_timeout);
    std::fprintf(stderr, "hallux-controller: %lld commands sent, %lld QP fallbacks\n", node.commands_sent(),
                 node.fallbacks());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-controller: %s\n", e.what());
    return 1;
  }
}
