// hallux-controller: the momentum-based whole-body QP controller on the LCM bus.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>

#include "hallux/cli/number_checks.hpp"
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
      "hold if the QP fails, reported on STATUS); takes the ICP reference from WALKING_PLAN when one\n"
      "arrives, else balances over the support polygon centre. Ends when the plant ends its run,\n"
      "on SIGINT/SIGTERM, or after --idle-timeout s without state (exit 2)."};
  std::string model_name = "toe", lcm_url;
  double idle_timeout = 10.0;
  long long run_id = 0;
  controller::ControllerOptions o;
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
  app.add_option("--mu", o.mu, "friction coefficient assumed by the QP")->capture_default_str()->check(cli::Positive);
  app.add_option("--toe-stiffness", o.toe_stiffness, "toe spring, N m/rad (must match the plant)")->capture_default_str()
      ->check(cli::NonNegative);
  app.add_option("--toe-damping", o.toe_damping, "toe damper, N m s/rad (must match the plant)")->capture_default_str()
      ->check(cli::NonNegative);
  app.add_option("--k-icp", o.icp.k_icp, "ICP feedback gain")->capture_default_str();
  app.add_option("--cmp-margin", o.icp.cmp_margin, "m, desired CMP kept this far inside the support polygon")
      ->capture_default_str();
  app.add_option("--kp-height", o.icp.kp_height, "CoM height P gain, 1/s^2")->capture_default_str();
  app.add_option("--kd-height", o.icp.kd_height, "CoM height D gain, 1/s")->capture_default_str();
  app.add_option("--k-angular", o.icp.k_angular, "angular momentum damping, 1/s")->capture_default_str();
  app.add_option("--w-linear-momentum", o.w_linear_momentum, "QP weight")->capture_default_str();
  app.add_option("--w-angular-momentum", o.w_angular_momentum, "QP weight")->capture_default_str();
  app.add_option("--w-rho", o.w_rho, "QP weight, contact force multipliers")->capture_default_str();
  app.add_option("--w-vdot", o.w_vdot, "QP weight, accelerations")->capture_default_str();
  app.add_option("--w-foot", o.w_foot, "QP weight, feet in contact")->capture_default_str();
  app.add_option("--kp-foot", o.kp_foot, "feet in contact: pose gain, 1/s^2")->capture_default_str();
  app.add_option("--w-pelvis", o.w_pelvis, "QP weight, pelvis orientation")->capture_default_str();
  app.add_option("--kp-pelvis", o.kp_pelvis, "pelvis orientation gain, 1/s^2")->capture_default_str();
  app.add_option("--kd-pelvis", o.kd_pelvis, "pelvis orientation gain, 1/s")->capture_default_str();
  app.add_option("--w-chest", o.w_chest, "QP weight, chest orientation")->capture_default_str();
  app.add_option("--w-posture", o.w_posture, "QP weight, privileged posture")->capture_default_str();
  app.add_option("--kp-posture", o.kp_posture, "privileged posture gain, 1/s^2")->capture_default_str();
  app.add_option("--kd-posture", o.kd_posture, "privileged posture gain, 1/s")->capture_default_str();
  // Until every option has its own range: at least no NaN or inf reaches the QP.
  for (CLI::Option* opt : app.get_options())
    if (opt->get_type_name() == "FLOAT") opt->check(cli::Finite);
  HALLUX_CLI_PARSE(app, argc, argv);
  n.run_id = run_id;
  try {
    const model::RobotModel robot = model::load_urdf(model::resolve_model(model_name));
    lcm::LCM lcm(lcm_url);
    if (!lcm.good()) {
      std::fprintf(stderr, "hallux-controller: cannot open LCM at '%s'\n", lcm_url.c_str());
      return 1;
    }
    controller::WholeBodyController wbc(robot, o);
    controller::ControllerNode node(lcm, wbc, n);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const PeerEnd end = serve_until_plant_ends(lcm, node.run(), g_stop, {"hallux-controller", lcm_url, idle_timeout});
    std::fprintf(stderr, "hallux-controller: %s; %lld commands sent, %lld QP fallbacks, %lld states waited for their plan\n",
                 to_string(end), node.commands_sent(), node.fallbacks(), node.plans_waited_for());
    return exit_code(end);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-controller: %s\n", e.what());
    return 1;
  }
}
