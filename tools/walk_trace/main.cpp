// hallux-walk-trace: the walk of hallux-walk (the same loop, nodes and
// options) with the controller's numbers printed every --print-every ticks
// and written per tick to a CSV (--csv), for tuning the controller: modes,
// knee states, ICP/CMP, commanded and plant forces, task costs, QP figures.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "hallux/model/model_files.hpp"
#include "hallux/walk/walk_cli.hpp"
#include "hallux/walk/walk_runner.hpp"
#include "trace_observer.hpp"

int main(int argc, char** argv) {
  using namespace hallux;
  CLI::App app{
      "hallux-walk-trace: hallux-walk's walk (plant, planner and controller nodes in lockstep over memq://)\n"
      "printing the controller's numbers every --print-every ticks and writing a per-tick CSV (--csv), for\n"
      "tuning the walk. Controller parameters: --controller-param KEY=VALUE (--controller-params lists them).\n"
      "Exit codes as hallux-walk's."};
  walk::WalkCli cli;
  std::string csv_path;
  int print_every = 50;
  bool timing = false;
  walk::add_walk_options(app, cli);
  app.add_option("--print-every", print_every, "ticks between lines (0: none)")->capture_default_str();
  app.add_option("--csv", csv_path, "per-tick CSV output");
  app.add_flag("--timing", timing, "print the controller's tick time p50/p99 by part at the end");
  CLI11_PARSE(app, argc, argv);
  try {
    if (walk::finish_walk_options(cli)) return 0;
    const model::RobotModel robot = model::load_urdf(model::resolve_model(cli.options.model));
    tools::TraceObserver trace(robot, print_every, csv_path);
    cli.options.observers.push_back([&trace](const walk::TickView& v) { trace.observe(v); });
    const walk::WalkResult r = walk::run_walk(cli.options);
    std::printf("%s: %s\n", walk::to_string(r.end), r.message.c_str());
    std::printf("final feet L (%.3f %.3f) R (%.3f %.3f); planned L (%.3f %.3f) R (%.3f %.3f)\n", r.feet[0].position.x(),
                r.feet[0].position.y(), r.feet[1].position.x(), r.feet[1].position.y(), r.planned_final[0].position.x(),
                r.planned_final[0].position.y(), r.planned_final[1].position.x(), r.planned_final[1].position.y());
    std::printf("largest slide of a support foot: %.4f m\n", r.max_slide);
    trace.print_summary(timing);
    return walk::exit_code(r);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-walk-trace: %s\n", e.what());
    return 1;
  }
}
