// hallux-bench-plant: real-time factor and per-tick cost of the Simbody plant
// standing under the joint hold (aimed at >= 10x real time).
#include <CLI/CLI.hpp>

#include <cstdio>

#include "bench.hpp"
#include "hallux/cli/number_checks.hpp"
#include "hallux/plant/plant_cli.hpp"

namespace {

void print_in_process(const std::string& model, const char* which, const hallux::bench::InProcessResult& r) {
  std::printf("%-5s in-process, %s: %.2fx real time (%.2f sim s in %.3f wall s), substep %.3f ms\n", model.c_str(),
              which, r.sim_seconds / r.wall_seconds, r.sim_seconds, r.wall_seconds, r.integrator_step * 1e3);
  std::printf("%-5s   step        us/tick p50 %7.1f  p99 %7.1f  mean %7.1f  max %7.1f\n", model.c_str(), r.step.p50,
              r.step.p99, r.step.mean, r.step.max);
  std::printf("%-5s   fill_state  us/tick p50 %7.1f  p99 %7.1f  mean %7.1f  max %7.1f\n", model.c_str(),
              r.fill_state.p50, r.fill_state.p99, r.fill_state.mean, r.fill_state.max);
  std::printf("%-5s   standing check: foot slip %.3f mm, pelvis drift %.3f mm\n", model.c_str(), r.worst_slip * 1e3,
              r.worst_drift * 1e3);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hallux;
  CLI::App app{
      "hallux-bench-plant: runs the plant standing under the joint hold (hallux-hold's law and\n"
      "gains) in-process without LCM and prints the real-time factor, microseconds per 1 ms tick\n"
      "(p50/p99) of Plant::step and of fill_state, and the integrator substep, beside the same for the\n"
      "other step (the reference step, springs explicit at 1/3 ms, beside the default one-tick step,\n"
      "springs implicit; or the one-tick step beside --explicit-stiffness) and the ratio. --node also runs\n"
      "PlantNode (lockstep) + HoldNode over memq:// and prints that loop's real-time factor."};
  std::string model = "both";
  bench::BenchOptions o;
  bool node = false, node_only = false, check = false, reference = true;
  app.add_option("--model", model, "flat, toe, both, or a URDF path")->capture_default_str();
  app.add_option("--seconds", o.seconds, "simulated seconds timed")
      ->capture_default_str()
      ->check(hallux::cli::InRange(1e-3, 3600));
  app.add_option("--settle", o.settle, "simulated seconds run before timing")
      ->capture_default_str()
      ->check(hallux::cli::InRange(0, 3600));
  plant::add_plant_options(app, o.plant);
  app.add_option("--contact-stiffness", o.plant.contact.stiffness, "Pa")
      ->capture_default_str()
      ->check(hallux::cli::Positive);
  app.add_flag("--check", check, "also check that changed torques are applied, never stale (exit 2 if not)");
  app.add_flag("!--no-reference", reference,
               "do not also run the other step (the reference step beside the default one-tick step, or the one-tick "
               "step beside --explicit-stiffness)");
  app.add_flag("--node", node, "also run the memq PlantNode + HoldNode loop");
  app.add_flag("--node-only", node_only, "run only the memq loop");
  HALLUX_CLI_PARSE(app, argc, argv);
  if (!(o.seconds > 0.0)) {
    std::fprintf(stderr, "hallux-bench-plant: --seconds must be > 0\n");
    return 1;
  }
  const std::vector<std::string> models =
      model == "both" ? std::vector<std::string>{"flat", "toe"} : std::vector<std::string>{model};
  try {
    for (const std::string& m : models) {
      o.model = m;
      if (check) {
        const std::string failure = bench::check_torque_changes(o);
        std::printf("%-5s torque-change check: %s\n", m.c_str(), failure.empty() ? "ok" : failure.c_str());
        if (!failure.empty()) return 2;
      }
      if (!node_only) {
        const bench::InProcessResult r = bench::run_in_process(o);
        print_in_process(m, "as asked", r);
        if (reference) {
          // The other step in the same run (the machine's speed varies within
          // minutes): the reference step beside the one-tick step, whichever was asked.
          bench::BenchOptions other = o;
          other.plant.implicit_stiffness = !o.plant.implicit_stiffness;
          other.plant.integrator_step = 0.0;
          const bench::InProcessResult ro = bench::run_in_process(other);
          print_in_process(
              m, other.plant.implicit_stiffness ? "one tick (implicit springs)" : "reference (explicit springs)", ro);
          const bench::InProcessResult& one_tick = o.plant.implicit_stiffness ? r : ro;
          const bench::InProcessResult& explicit_step = o.plant.implicit_stiffness ? ro : r;
          std::printf(
              "%-5s   one tick / reference: %.2fx the real-time factor, %.2fx the step's mean us/tick\n", m.c_str(),
              (one_tick.sim_seconds / one_tick.wall_seconds) / (explicit_step.sim_seconds / explicit_step.wall_seconds),
              one_tick.step.mean / explicit_step.step.mean);
        }
      }
      if (node || node_only) {
        const bench::NodeResult r = bench::run_node_loop(o);
        std::printf("%-5s memq PlantNode+HoldNode: %.2fx real time (%.2f sim s in %.3f wall s)%s\n", m.c_str(),
                    r.sim_seconds / r.wall_seconds, r.sim_seconds, r.wall_seconds,
                    r.finished ? "" : "  [did not finish]");
      }
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-bench-plant: %s\n", e.what());
    return 1;
  }
  return 0;
}
