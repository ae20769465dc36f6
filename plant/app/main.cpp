// hallux-plant: the simulated Atlas on the LCM bus.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "hallux/cli/number_checks.hpp"
#include "hallux/model/model_files.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/plant/final_state.hpp"
#include "hallux/plant/plant_cli.hpp"
#include "hallux/plant/plant_node.hpp"
#include "hallux/plant/push_spec.hpp"
#include "hallux/plant/terrain_start.hpp"

namespace {
hallux::plant::PlantNode* g_node = nullptr;
void on_signal(int) {
  if (g_node) g_node->request_stop();
}
}  // namespace

int main(int argc, char** argv) {
  using namespace hallux;
  namespace cli = hallux::cli;
  CLI::App app{
      "hallux-plant: Simbody simulation of Atlas v3 on an LCM bus.\n"
      "Publishes ROBOT_STATE every 1 ms tick and integrates tick k once JOINT_COMMAND for tick k\n"
      "arrives (lockstep), or against the wall clock with the newest command held (realtime).\n"
      "Exit codes: 0 finished, 1 error (a bad command line or model, or the integrator failed: the state\n"
      "before the failed step is kept), 2 no command (or, with --wait-for-plan, no plan) from a peer,\n"
      "3 the robot fell (pelvis below --fall-height, a foot in planned support slid more than\n"
      "--slide-limit, or no foot on the ground for 0.5 s), 4 stopped (SIGINT/SIGTERM or SIM_CONTROL stop).\n"
      "--final-state is written however the run ends."};
  std::string model_name = "toe", lcm_url, mode = "lockstep", final_state;
  std::vector<std::string> pushes;
  long long run_id = 0;
  plant::PlantOptions popt;
  plant::PlantNodeOptions nopt;
  model::StandingPoseOptions pose_opt;
  app.add_option("--model", model_name, "flat, toe, or a URDF path")->capture_default_str();
  app.add_option("--lcm-url", lcm_url, "LCM provider URL (default: $LCM_DEFAULT_URL or LCM's default)");
  app.add_option("--mode", mode, "lockstep (deterministic) or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  app.add_option("--duration", nopt.duration, "simulated seconds; 0 runs until stopped")
      ->capture_default_str()
      ->check(cli::NonNegative);
  plant::add_plant_options(app, popt);
  app.add_option("--stance-width", pose_opt.stance_width, "initial stance, m between sole centres")
      ->capture_default_str()
      ->check(cli::InRange(0.05, 0.6));
  app.add_option("--pelvis-height", pose_opt.root_height, "initial pelvis height, m")
      ->capture_default_str()
      ->check(cli::InRange(0.5, 1.0));
  app.add_option("--peer-timeout", nopt.peer_timeout, "wall s without a command before ending the run")
      ->capture_default_str()
      ->check(cli::InRange(0.01, 3600.0));
  app.add_option("--fall-height", nopt.fall_height,
                 "pelvis height above the ground under it, m, below which the robot has fallen")
      ->capture_default_str()
      ->check(cli::InRange(0.0, 1.5));
  app.add_option("--slide-limit", nopt.slide_limit,
                 "m a foot the plan has in support may slide before the run ends as a fall (0 = off)")
      ->capture_default_str()
      ->check(cli::NonNegative);
  app.add_option("--effort-scale", nopt.torque_limits.effort_scale,
                 "a joint's torque is clamped at this many times its URDF effort limit (1 = the limit itself; "
                 "the walk asks up to 1.95x); torques above the limit are counted and reported")
      ->capture_default_str()
      ->check(cli::InRange(0.1, 100.0));
  app.add_flag("--wait-for-plan", nopt.wait_for_plan,
               "lockstep: step tick k only after WALKING_PLAN(k) too, so the controller always has plan k-1 "
               "at tick k (tools/hallux sets it when a planner runs)");
  app.add_option("--push", pushes,
                 "push at a simulated time, T:FX,FY,FZ:DURATION[:BODY] (s, N, s; default body the "
                 "pelvis), e.g. 2.5:400,0,0:0.1; may be repeated");
  app.add_option("--resend-after", nopt.resend_after, "lockstep: wall s before an unanswered state is sent again")
      ->capture_default_str()
      ->check(cli::InRange(0.001, 60.0));
  app.add_option("--final-state", final_state, "write the final state as text (17 digits) to FILE");
  app.add_option("--state-every", nopt.state_every, "realtime: publish state every n ticks")
      ->capture_default_str()
      ->check(cli::WholeInRange(1, 1000000));
  app.add_option("--run-id", run_id,
                 "this run's id in every message (peers answer only it; tools/hallux gives "
                 "one to every process); 0 = a random one")
      ->check(cli::WholeInRange(0, 9007199254740991LL));
  app.add_flag("--quiet", nopt.quiet, "no progress lines");
  HALLUX_CLI_PARSE(app, argc, argv);
  nopt.run_id = run_id;
  nopt.realtime = mode == "realtime";

  try {
    for (const std::string& p : pushes) nopt.pushes.push_back(plant::parse_push(p));
    popt.model_path = model::resolve_model(model_name);
    const model::RobotModel robot = model::load_urdf(popt.model_path);
    const model::StandingPoseResult standing = model::solve_standing_pose(robot, pose_opt);
    plant::Plant plant(robot, popt);
    lcm::LCM lcm(lcm_url);
    if (!lcm.good()) {
      std::fprintf(stderr,
                   "hallux-plant: cannot open LCM at '%s': for udpm, loopback needs multicast "
                   "(see README, 'Multicast troubleshooting')\n",
                   lcm_url.c_str());
      return 1;
    }
    plant::PlantNode node(lcm, plant, plant::standing_on_terrain(robot, standing.pose, popt.terrain), nopt);
    g_node = &node;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    if (!nopt.quiet)
      std::fprintf(stderr, "hallux-plant: %s (%d joints, %.2f kg), %s, step %.2f ms, duration %.1f s, run %lld\n",
                   popt.model_path.c_str(), robot.num_joints(), robot.total_mass(), mode.c_str(),
                   plant.integrator_step() * 1e3, nopt.duration, static_cast<long long>(node.run_id()));
    const plant::RunEnd end = node.run();
    g_node = nullptr;
    if (!final_state.empty()) plant::write_final_state_file(plant, final_state);
    return static_cast<int>(end);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-plant: %s\n", e.what());
    return 1;
  }
}
