// hallux-walk: the whole walk -- plant, planner and controller -- in one
// process over memq://, in deterministic lockstep.
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>

#include "hallux/cli/number_checks.hpp"
#include "hallux/model/model_files.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/plant/terrain_start.hpp"
#include "hallux/walk/records_csv.hpp"
#include "hallux/walk/walk_cli.hpp"
#include "hallux/walk/walk_runner.hpp"

namespace {
hallux::plant::PlantNode* g_node = nullptr;
void on_signal(int) {
  if (g_node) g_node->request_stop();
}
}  // namespace

int main(int argc, char** argv) {
  using namespace hallux;
  CLI::App app{
      "hallux-walk: the walk in one process: hallux-plant's, hallux-planner's and hallux-controller's nodes\n"
      "on LCM's memq:// provider in lockstep (the same final state as the three processes under\n"
      "tools/hallux). Prints a progress line every simulated second and how the walk ended.\n"
      "Exit codes: 0 completed, 1 error, 2 a node stopped answering, 3 fell (pelvis below --fall-height,\n"
      "or a foot in planned support slid more than --slide-limit). Bad input exits 1 with what was wrong."};
  walk::WalkCli cli;
  cli.options.quiet = false;
  std::string ticks_csv;
  bool plan_only = false, quiet = false;
  walk::add_walk_options(app, cli);
  app.add_option("--log", cli.options.log_path,
                 "write every channel to this LCM log (lcm-logplayer, hallux-render --log)");
  app.add_option("--final-state", cli.options.final_state_path,
                 "write the final state as text (hallux-plant's format)");
  app.add_option("--ticks-csv", ticks_csv, "write the per-tick records (GRF, contacts, support) as CSV");
  app.add_flag("--plan-only", plan_only, "print when the plan ends and the run's duration, run nothing");
  app.add_flag("--quiet", quiet, "no progress lines");
  HALLUX_CLI_PARSE(app, argc, argv);
  try {
    if (walk::finish_walk_options(cli)) return 0;
    cli.options.quiet = quiet;
    if (plan_only) {
      const model::RobotModel robot = model::load_urdf(model::resolve_model(cli.options.model));
      const walk::WalkPreview p = walk::preview_walk(
          robot,
          plant::standing_on_terrain(robot, model::solve_standing_pose(robot, {}).pose, cli.options.plant.terrain),
          cli.options.gait, cli.options.plant.terrain);
      for (const std::string& note : p.terrain_notes) std::printf("terrain: %s\n", note.c_str());
      std::printf("plan ends at %.3f s after %d steps; duration %.3f s\n", p.end_time, p.steps,
                  walk::walk_duration(cli.options, p));
      return 0;
    }
    cli.options.record_ticks = !ticks_csv.empty();
    cli.options.on_running = [](plant::PlantNode* node) {
      g_node = node;
      std::signal(SIGINT, on_signal);
      std::signal(SIGTERM, on_signal);
    };
    const walk::WalkResult r = walk::run_walk(cli.options);
    if (!ticks_csv.empty()) walk::write_records_csv_file(r.records, ticks_csv);
    const walk::WalkTiming& t = r.timing;
    const double w = t.wall > 0 ? 100.0 / t.wall : 0.0;
    std::fprintf(stderr, "hallux-walk: %s: %s\n", walk::to_string(r.end), r.message.c_str());
    std::fprintf(stderr,
                 "hallux-walk: %.3f s simulated in %.2f s wall (%.2fx real time, %.0f ticks/s): plant %.0f %%, "
                 "planner %.0f %%, controller %.0f %%, messaging %.0f %%, recording %.0f %%; %d replans, "
                 "%lld QP fallbacks, largest support-foot slide %.4f m\n",
                 t.simulated, t.wall, t.real_time_factor(), t.ticks_per_second(), t.plant * w, t.planner * w,
                 t.controller * w, t.messaging * w, t.recording * w, r.replans, r.controller_fallbacks, r.max_slide);
    for (const planner::StepAdjustment& a : r.step_adjustments)
      std::fprintf(stderr, "hallux-walk: step adjusted at t=%.3f s: ICP %.3f m off, step %d moved (%+.3f, %+.3f) m\n",
                   a.t, a.icp_error.norm(), a.step, a.shift.x(), a.shift.y());
    const Eigen::Vector3d p = r.base.translation();
    std::printf("end %s\nt %.3f\npelvis %.4f %.4f %.4f\n", walk::to_string(r.end), r.end_time, p.x(), p.y(), p.z());
    for (int side = 0; side < 2; ++side)
      std::printf("%s_foot %.4f %.4f %.4f planned %.4f %.4f %.4f\n", side == 0 ? "left" : "right",
                  r.feet[side].position.x(), r.feet[side].position.y(), r.feet[side].position.z(),
                  r.planned_final[side].position.x(), r.planned_final[side].position.y(),
                  r.planned_final[side].position.z());
    return walk::exit_code(r);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-walk: %s\n", e.what());
    return 1;
  }
}
