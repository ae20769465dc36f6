// hallux-bench-controller: the controller's tick time, standing (no steps)
// or walking, in hallux-walk's loop (plant, planner and controller nodes in
// lockstep over memq://).  Prints figures, asserts nothing.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "hallux/walk/tick_timing.hpp"
#include "hallux/walk/walk_cli.hpp"
#include "hallux/walk/walk_runner.hpp"

int main(int argc, char** argv) {
  using namespace hallux;
  CLI::App app{
      "hallux-bench-controller: the controller's tick time p50/p99 by part (dynamics, walking layer,\n"
      "kinematics, QP build, QP solve, inverse dynamics) and QP iterations, standing for --duration s\n"
      "(default) or over the walk (--walk), in hallux-walk's loop. Prints figures, asserts nothing."};
  walk::WalkCli cli;
  bool walking = false;
  cli.options.duration = 5.0;
  walk::add_walk_options(app, cli);
  app.add_flag("--walk", walking, "time the paper's walk (or --gait ...) instead of standing");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!walking) {  // standing: a plan without steps
      cli.gait.insert(cli.gait.begin(), {"steps=0", "closing_step=false"});
    }
    if (walk::finish_walk_options(cli)) return 0;
    walk::TickTiming timing;
    cli.options.observers.push_back([&timing](const walk::TickView& v) { timing.add(v.controller); });
    const walk::WalkResult r = walk::run_walk(cli.options);
    std::printf("hallux-bench-controller: %s model, %s, %s: %s\n", cli.options.model.c_str(),
                walking ? "walking" : "standing", walk::to_string(r.end), r.message.c_str());
    timing.print("controller tick time");
    const walk::WalkTiming& t = r.timing;
    std::printf("closed loop: %.3f s simulated in %.2f s wall (%.2fx real time; controller %.0f %%)\n", t.simulated,
                t.wall, t.real_time_factor(), t.wall > 0 ? 100.0 * t.controller / t.wall : 0.0);
    return walk::exit_code(r);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-bench-controller: %s\n", e.what());
    return 1;
  }
}
