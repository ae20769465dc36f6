// hallux-bench-fit: wall time of one toe-spring fit.  Prints figures;
// asserts nothing.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <thread>

#include "fit/fit.hpp"
#include "fit/human_reference.hpp"
#include "hallux/cli/number_checks.hpp"

namespace ft = hallux::fit_toe;

int main(int argc, char** argv) {
  CLI::App app{
      "hallux-bench-fit: one hallux-fit-toe fit (same defaults) timed end to end: wall time,\n"
      "walks, seconds per walk.  GRF files as hallux-fit-toe takes them; none: the built-in reference.",
      "hallux-bench-fit"};
  std::vector<std::string> files;
  ft::FitOptions fo;
  int steps = 3, jobs = 0;
  fo.scan = 4;
  fo.max_iterations = 8;
  app.add_option("files", files, "human GRF files (.mot/.csv)");
  namespace cli = hallux::cli;
  app.add_option("--steps", steps, "forward steps of the walk")->capture_default_str()->check(cli::WholeInRange(3, 20));
  app.add_option("--start-stiffness", fo.start.stiffness, "N m/rad")->capture_default_str()->check(cli::Positive);
  app.add_option("--scan", fo.scan, "bracket points")->capture_default_str()->check(cli::WholeInRange(0, 1000));
  app.add_option("--max-iterations", fo.max_iterations, "Ceres iterations")
      ->capture_default_str()
      ->check(cli::WholeInRange(0, 1000));
  app.add_option("--jobs", jobs, "walks at once (0 = cores)")->capture_default_str()->check(cli::WholeInRange(0, 256));
  HALLUX_CLI_PARSE(app, argc, argv);
  try {
    const ft::HumanReference human = ft::load_human_reference(files, {});
    hallux::walk::WalkOptions w;
    w.gait.steps = steps;
    ft::Evaluator ev(ft::make_simulation_setup(w, 0, {}), human.profile, {}, jobs);
    const ft::FitResult r = ft::fit_toe_spring(ev, fo, &std::cout);
    std::printf(
        "\none fit: %.1f s wall (%.1f min) on %u cores, %d walks at once: %d walks, %.1f s wall per walk, "
        "%zu iterations; k %.1f -> %.1f N m/rad, cost %.4g -> %.4g\n",
        r.wall_s, r.wall_s / 60, std::thread::hardware_concurrency(), ev.jobs(), r.simulations,
        r.simulations ? r.wall_s * ev.jobs() / r.simulations : 0.0, r.iterations.size(), r.start.stiffness,
        r.fitted.stiffness, r.at_start.cost, r.at_fitted.cost);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-bench-fit: %s\n", e.what());
    return 1;
  }
  return 0;
}
