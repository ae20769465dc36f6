// hallux-planner: the ICP walking planner as a process (ROBOT_STATE in,
// WALKING_PLAN out), or with --write-plan a one-shot plan from the model's
// standing posture written as CSV and a gnuplot PNG for people to look at.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include "hallux/cli/number_checks.hpp"
#include "hallux/model/kinematics.hpp"
#include "hallux/model/model_files.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/planner/config_file.hpp"
#include "hallux/planner/plan_export.hpp"
#include "hallux/planner/planner_node.hpp"
#include "hallux/serve_until_plant_ends.hpp"
#include "hallux/terrain/terrain_spec.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

using namespace hallux;

// Plans from the standing posture and writes plan.csv, footholds.csv,
// outlines.csv, plan.gp and (gnuplot) plan.png into `dir`.
int write_plan(const model::RobotModel& robot, const planner::GaitParameters& gait, const terrain::Terrain& ground,
               const std::string& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const auto standing = model::solve_standing_pose(robot, {});
  const auto feet = planner::footholds_from_pose(robot, standing.pose);
  const Eigen::Vector3d com =
      model::centre_of_mass(robot, model::forward_kinematics(robot, standing.pose.base, standing.pose.q));
  planner::WalkingPlan plan(planner::make_setup(robot, gait, com.z(), ground), feet, com.head<2>());
  const planner::Foothold initial[2] = {feet[0], feet[1]};
  plan.start(gait.start_delay, planner::make_footsteps(initial, gait));
  for (const std::string& note : plan.terrain_notes())
    std::fprintf(stderr, "hallux-planner: terrain: %s\n", note.c_str());

  const std::string base = fs::absolute(dir).string() + "/";
  std::ofstream(base + "plan.csv") << [&] {
    std::ostringstream s;
    planner::write_plan_csv(s, plan, 0.0, plan.end_time() + 0.5, 0.002);
    return s.str();
  }();
  {
    std::ofstream f(base + "footholds.csv");
    planner::write_footholds_csv(f, plan);
  }
  {
    std::ofstream f(base + "outlines.csv");
    planner::write_outlines_csv(f, plan);
  }
  const auto& c = plan.setup().cmp[0];
  char title[256];
  std::snprintf(title, sizeof title, "%s: omega %.3f 1/s (z %.3f m), entry %+.4f m, exit %+.4f m from the sole centre",
                robot.name.c_str(), plan.setup().omega, plan.setup().com_height, c.entry.x(), c.exit.x());
  {
    std::ofstream f(base + "plan.gp");
    f << planner::gnuplot_script(base + "plan.png", base + "plan.csv", base + "footholds.csv", base + "outlines.csv",
                                 title);
  }
  std::printf("%s\nrest point (%.4f, %.4f) m; plan ends at %.3f s\n", title, plan.rest_point().x(),
              plan.rest_point().y(), plan.end_time());
  const std::string cmd = "gnuplot '" + base + "plan.gp'";
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "hallux-planner: gnuplot failed (install gnuplot-nox); the CSV files are in %s\n",
                 dir.c_str());
    return 1;
  }
  std::printf("wrote %splan.png\n", base.c_str());
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hallux-planner: ICP walking planner. Answers each ROBOT_STATE with a WALKING_PLAN for the same\n"
      "tick; walks the default footsteps (or the latest FOOTSTEP_PLAN) after --start-delay s of standing.\n"
      "Gait values: defaults < --config FILE < command-line options.\n"
      "Ends when the plant ends its run (exit 0), on SIGINT/SIGTERM (0), or when the plant has been silent\n"
      "for --idle-timeout s (exit 2). Bad input exits 1 with what was wrong."};
  std::string model_name = "toe", lcm_url, config, write_dir, first_foot, terrain_spec;
  double idle_timeout = 10.0;
  long long run_id = 0;
  bool no_closing = false, no_replan = false;
  planner::GaitParameters cli;  // what the command line says
  std::vector<std::pair<CLI::Option*, std::function<void(planner::GaitParameters&)>>> overrides;
  // Each is checked finite here; GaitParameters::validate() then checks its range.
  auto number = [&](const char* name, auto planner::GaitParameters::*field, const char* help) {
    CLI::Option* o = app.add_option(name, cli.*field, help)->capture_default_str()->check(hallux::cli::Finite);
    overrides.push_back({o, [field, &cli](planner::GaitParameters& p) { p.*field = cli.*field; }});
  };
  app.add_option("--model", model_name, "flat, toe, or a URDF path (must match the plant's)")->capture_default_str();
  app.add_option("--lcm-url", lcm_url, "LCM provider URL");
  app.add_option("--config", config, "gait parameters, 'key = value' lines (keys as the long options, with _)");
  number("--steps", &planner::GaitParameters::steps, "forward steps, without the closing step");
  number("--step-length", &planner::GaitParameters::step_length, "m");
  number("--step-width", &planner::GaitParameters::step_width, "m between sole centres; 0 keeps the stance");
  number("--swing-height", &planner::GaitParameters::swing_height, "m, apex above the straight line");
  number("--swing-time", &planner::GaitParameters::swing_time, "s");
  number("--touchdown-speed", &planner::GaitParameters::touchdown_speed,
         "m/s, the swing's end straight down at this speed (0 = land at rest)");
  number("--touchdown-height", &planner::GaitParameters::touchdown_height,
         "m above the foothold where that descent starts");
  number("--transfer-time", &planner::GaitParameters::transfer_time, "s, double support before a step");
  number("--initial-transfer-time", &planner::GaitParameters::initial_transfer_time, "s, first transfer from rest");
  number("--final-transfer-time", &planner::GaitParameters::final_transfer_time, "s, into the rest point");
  number("--preview-steps", &planner::GaitParameters::preview_steps, "CMP way-points planned ahead (0 = all)");
  number("--start-delay", &planner::GaitParameters::start_delay, "s of standing before the first step");
  number("--com-height", &planner::GaitParameters::com_height, "m for omega; 0 = the first state's CoM height");
  number("--toe-fraction", &planner::GaitParameters::toe_fraction,
         "flat foot: sole fraction treated as toe for the CMPs");
  CLI::Option* first =
      app.add_option("--first-foot", first_foot, "left or right")->check(CLI::IsMember({"left", "right"}));
  CLI::Option* closing = app.add_flag("--no-closing-step", no_closing, "end with the feet apart");
  CLI::Option* replan = app.add_flag("--no-replan", no_replan, "do not follow measured footholds");
  app.add_option("--terrain", terrain_spec,
                 "the plant's ground: flat (default), step:X:H or a file of boxes 'x0 x1 y0 y1 z_top' (footholds "
                 "on it, swings over it)");
  app.add_option("--idle-timeout", idle_timeout,
                 "wall s without the plant's ROBOT_STATE before giving up on it (exit 2); before any, the s after "
                 "which to say what to check")
      ->capture_default_str()
      ->check(hallux::cli::InRange(0.1, 86400.0));
  app.add_option("--run-id", run_id, "answer only this run (hallux-plant --run-id); 0 = the first plant heard")
      ->check(hallux::cli::WholeInRange(0, 9007199254740991LL));
  app.add_option("--write-plan", write_dir, "plan from the model's standing posture, write CSV + PNG into DIR, exit");
  HALLUX_CLI_PARSE(app, argc, argv);
  try {
    planner::GaitParameters gait;
    if (!config.empty()) planner::read_config_file(config, gait);
    for (auto& [option, apply] : overrides)
      if (option->count() > 0) apply(gait);
    if (first->count() > 0) gait.first_side = first_foot == "left" ? planner::kLeft : planner::kRight;
    if (closing->count() > 0) gait.closing_step = false;
    if (replan->count() > 0) gait.replan_at_touchdown = false;
    gait.validate();

    const terrain::Terrain ground = terrain::parse_terrain(terrain_spec);
    const model::RobotModel robot = model::load_urdf(model::resolve_model(model_name));
    if (!write_dir.empty()) return write_plan(robot, gait, ground, write_dir);

    lcm::LCM lcm(lcm_url);
    if (!lcm.good()) {
      std::fprintf(stderr, "hallux-planner: cannot open LCM at '%s'\n", lcm_url.c_str());
      return 1;
    }
    planner::PlannerNodeOptions options;
    options.gait = gait;
    options.terrain = ground;
    options.run_id = run_id;
    planner::PlannerNode node(lcm, robot, options);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const PeerEnd end = serve_until_plant_ends(lcm, node.run(), g_stop, {"hallux-planner", lcm_url, idle_timeout});
    std::fprintf(stderr,
                 "hallux-planner: %s; %lld plans sent, %lld sent again, %d replans, %zu step adjustments, %d inputs "
                 "rejected\n",
                 to_string(end), node.plans_sent(), node.plans_resent(), node.replans(), node.adjustments().size(),
                 node.rejected());
    return exit_code(end);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-planner: %s\n", e.what());
    return 1;
  }
}
