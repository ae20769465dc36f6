// hallux-bench-walk: how fast the walk runs, in one process (hallux_walk_run
// over memq://) and as three processes (tools/hallux: hallux-plant,
// hallux-planner, hallux-controller on UDP multicast in a private network
// namespace): real-time factor, ticks per second, and where the time goes.
// Prints figures; asserts nothing.
#include <CLI/CLI.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

#include "hallux/cli/number_checks.hpp"
#include "hallux/controller/parameter_table.hpp"
#include "hallux/model/model_files.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/walk/walk_cli.hpp"
#include "hallux/walk/walk_runner.hpp"
#include "process_cpu.hpp"

namespace {

using namespace hallux;
namespace fs = std::filesystem;

// One run's figures: microseconds of wall time per tick and the real-time factor.
struct RunFigures {
  double us_per_tick = 0.0, real_time = 0.0;
  bool ok = false;
};

const char* plant_step_name(const walk::WalkOptions& o) {
  return o.plant.implicit_stiffness ? "one-tick plant step" : "reference plant step, springs explicit at 1/3 ms";
}

RunFigures in_process(const walk::WalkOptions& options) {
  walk::WalkOptions o = options;
  o.record_ticks = false;
  const walk::WalkResult r = walk::run_walk(o);
  const walk::WalkTiming& t = r.timing;
  const double w = t.wall > 0 ? 100.0 / t.wall : 0.0;
  std::printf("one process (memq://, lockstep, %s): %s -- %s\n", plant_step_name(o), walk::to_string(r.end),
              r.message.c_str());
  std::printf("  %.3f s simulated in %.2f s wall: %.2fx real time, %.0f ticks/s, %.0f us per tick\n", t.simulated,
              t.wall, t.real_time_factor(), t.ticks_per_second(), t.ticks > 0 ? t.wall / t.ticks * 1e6 : 0.0);
  std::printf("  plant %.1f %%, planner %.1f %%, controller %.1f %%, messaging %.1f %%, recording %.1f %%\n",
              t.plant * w, t.planner * w, t.controller * w, t.messaging * w, t.recording * w);
  return {t.ticks > 0 ? t.wall / t.ticks * 1e6 : 0.0, t.real_time_factor(), t.ticks > 0};
}

// Runs tools/hallux with its output in `out_file`; samples its children's CPU.
RunFigures three_processes(const walk::WalkOptions& o, double duration, const std::string& bin, bool log,
                           const std::string& extra_plant_args, const std::string& placement) {
  const fs::path dir = fs::temp_directory_path() / ("hallux-bench-walk-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out_file = (dir / "launcher.txt").string();
  std::ostringstream plant_args, gait_file;
  plant_args.precision(17);
  plant_args << "--fall-height " << o.fall_height << " --slide-limit " << o.slide_limit << " --toe-stiffness "
             << o.plant.toe_stiffness << " --toe-damping " << o.plant.toe_damping
             << (o.plant.implicit_stiffness ? "" : " --explicit-stiffness") << ' ' << extra_plant_args;
  // The controller's parameters as a config file, so the controller process runs the runner's.
  const std::string controller_path = (dir / "controller.cfg").string();
  {
    controller::ControllerParameters parameters = o.controller;
    std::ofstream f(controller_path);
    controller::ParameterTable(parameters).write(f);
  }
  // The gait as a config file, so the planner gets exactly the runner's parameters.
  const std::string gait_path = (dir / "gait.cfg").string();
  {
    const planner::GaitParameters& g = o.gait;
    std::ofstream f(gait_path);
    f.precision(17);
    f << "steps = " << g.steps << "\nstep_length = " << g.step_length << "\nstep_width = " << g.step_width
      << "\nswing_height = " << g.swing_height << "\nswing_time = " << g.swing_time
      << "\ntransfer_time = " << g.transfer_time << "\ninitial_transfer_time = " << g.initial_transfer_time
      << "\nfinal_transfer_time = " << g.final_transfer_time << "\nstart_delay = " << g.start_delay
      << "\nfirst_foot = " << (g.first_side == planner::kLeft ? "left" : "right")
      << "\nclosing_step = " << (g.closing_step ? "true" : "false") << '\n';
  }
  std::vector<std::string> args = {std::string(HALLUX_SOURCE_DIR) + "/tools/hallux",
                                   "--bin",
                                   bin,
                                   "--model",
                                   o.model,
                                   "--duration",
                                   std::to_string(duration),
                                   "--log-dir",
                                   dir.string(),
                                   "--log-name",
                                   "run.lcmlog",
                                   "--plant-args",
                                   plant_args.str(),
                                   "--controller-args",
                                   "--controller-config " + controller_path,
                                   "--planner-args",
                                   "--config " + gait_path,
                                   "--placement",
                                   placement};
  if (!log) args.push_back("--no-log");
  for (const char* p : {"plant", "planner", "controller"}) args.push_back(p);

  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::perror("exec tools/hallux");
    ::_exit(127);
  }
  bench::ChildCpuSampler cpu(pid);
  bool marked = false;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    cpu.sample();
    if (!marked && cpu.has("hallux-plant")) {  // everyone else is up: leave their start-up out
      cpu.mark();
      marked = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const double launcher_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;

  std::ifstream in(out_file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string output = text.str();
  // hallux-plant's end line: "<end> at t=T s after W s wall (Rx real time; integrating I s, states S s, publishing P
  // s)"
  const std::regex end_line(
      R"(hallux-plant: (\w[\w ]*) at t=([0-9.]+) s after ([0-9.]+) s wall \(([0-9.]+)x real time; integrating ([0-9.]+) s, states ([0-9.]+) s, publishing ([0-9.]+) s\))");
  std::smatch m;
  std::printf("three processes (udpm in a private namespace, lockstep%s, placement %s): exit %d\n",
              log ? ", lcm-logger" : "", placement.c_str(), rc);
  if (!std::regex_search(output, m, end_line)) {
    std::printf("  no end line from hallux-plant; its output:\n%s\n", output.c_str());
    fs::remove_all(dir);
    return {};
  }
  const double t = std::stod(m[2]), wall = std::stod(m[3]);
  const double plant = std::stod(m[5]) + std::stod(m[6]);
  const double planner = cpu.cpu_since_mark("hallux-planner"), controller = cpu.cpu_since_mark("hallux-controller");
  const double logger = cpu.cpu_since_mark("lcm-logger") + cpu.cpu_since_mark("hallux-logger");
  const double w = wall > 0 ? 100.0 / wall : 0.0;
  std::printf(
      "  %s at t=%.3f s; %.2f s wall in the plant's loop (%.2f s with start-up): %.2fx real time, "
      "%.0f ticks/s, %.0f us per tick\n",
      m[1].str().c_str(), t, wall, launcher_wall, t / std::max(wall, 1e-9), t * 1000 / std::max(wall, 1e-9),
      wall / std::max(t * 1000, 1.0) * 1e6);
  std::printf(
      "  plant %.1f %% (its own clock; publishing ROBOT_STATE another %.1f %%), CPU of planner %.1f %%, "
      "controller %.1f %%%s; the rest, %.1f %% (wall - plant - controller: messaging, waking up, waiting "
      "for the CPU; the planner runs beside the controller)\n",
      plant * w, std::stod(m[7]) * w, planner * w, controller * w,
      log ? (", logger " + std::to_string(static_cast<int>(logger * w + 0.5)) + " %").c_str() : "",
      std::max(0.0, 100.0 - (plant + controller) * w));
  fs::remove_all(dir);
  return {wall / std::max(t * 1000, 1.0) * 1e6, t / std::max(wall, 1e-9), rc == 0};
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hallux-bench-walk: real-time factor of the walk in one process and in three processes\n"
      "(tools/hallux), ticks per second, and the share of plant, planner, controller and messaging.\n"
      "Prints figures, asserts nothing. CPU shares of the processes come from /proc (10 ms resolution)."};
  walk::WalkCli cli;
  std::string bin = std::string(HALLUX_BINARY_DIR) + "/bin", plant_args;
  std::string placement = "auto";
  bool only_one = false, only_three = false, no_log = false, other_step = false, other_placement = false;
  int repeat = 1;
  walk::add_walk_options(app, cli);
  app.add_option("--bin", bin, "where hallux-plant, -planner, -controller are")->capture_default_str();
  app.add_flag("--one-process", only_one, "only the in-process run");
  app.add_flag("--three-processes", only_three, "only the three-process run");
  app.add_flag("--no-log", no_log, "three processes without lcm-logger");
  app.add_option("--plant-args", plant_args, "more hallux-plant options for the three-process run");
  app.add_option("--placement", placement, "tools/hallux --placement for the three-process run")
      ->check(CLI::IsMember({"auto", "off"}))
      ->capture_default_str();
  app.add_flag("--other-placement", other_placement,
               "also run the three processes at the other --placement and print the ratio");
  app.add_flag("--other-step", other_step,
               "also run the one-process walk at the other plant step (the reference step beside the default "
               "one-tick step, or the one-tick step beside --explicit-stiffness) and print the ratio");
  app.add_option("--repeat", repeat, "runs of each, one process and three taking turns; then their medians")
      ->check(CLI::Range(1, 99))
      ->capture_default_str();
  HALLUX_CLI_PARSE(app, argc, argv);
  try {
    if (walk::finish_walk_options(cli)) return 0;
    const walk::WalkOptions& o = cli.options;
    const model::RobotModel robot = model::load_urdf(model::resolve_model(o.model));
    const walk::WalkPreview p = walk::preview_walk(robot, model::solve_standing_pose(robot, {}).pose, o.gait);
    const double duration = walk::walk_duration(o, p);
    std::printf("hallux-bench-walk: %s model, %d steps, plan ends at %.3f s, run %.3f s\n", o.model.c_str(), p.steps,
                p.end_time, duration);
    walk::WalkOptions other = o;
    other.plant.implicit_stiffness = !o.plant.implicit_stiffness;
    other.plant.integrator_step = 0.0;
    const std::string other_placement_name = placement == "auto" ? "off" : "auto";
    std::vector<double> one_us, three_us, one_rt, three_rt, other_rt, other_placement_rt;
    for (int k = 0; k < repeat; ++k) {
      if (repeat > 1) std::printf("run %d of %d\n", k + 1, repeat);
      if (!only_three) {
        const RunFigures f = in_process(o);
        if (f.ok) one_us.push_back(f.us_per_tick), one_rt.push_back(f.real_time);
      }
      if (other_step && !only_three) {
        const RunFigures f = in_process(other);
        if (f.ok) other_rt.push_back(f.real_time);
      }
      if (!only_one) {
        const RunFigures f = three_processes(o, duration, bin, !no_log, plant_args, placement);
        if (f.ok) three_us.push_back(f.us_per_tick), three_rt.push_back(f.real_time);
      }
      if (other_placement && !only_one) {
        const RunFigures f = three_processes(o, duration, bin, !no_log, plant_args, other_placement_name);
        if (f.ok) other_placement_rt.push_back(f.real_time);
      }
    }
    if (!one_rt.empty() && !other_rt.empty()) {
      const bool asked_one_tick = o.plant.implicit_stiffness;
      const double one_tick_rt = median(asked_one_tick ? one_rt : other_rt);
      const double reference_rt = median(asked_one_tick ? other_rt : one_rt);
      std::printf("one process, %s / %s: %.2fx the real-time factor (%.2fx against %.2fx)\n",
                  plant_step_name(asked_one_tick ? o : other), plant_step_name(asked_one_tick ? other : o),
                  one_tick_rt / std::max(reference_rt, 1e-9), one_tick_rt, reference_rt);
    }
    if (!three_rt.empty() && !other_placement_rt.empty()) {
      const double asked = median(three_rt), other_one = median(other_placement_rt);
      std::printf("three processes, placement %s / %s: %.2fx the real-time factor (%.2fx against %.2fx)\n",
                  placement.c_str(), other_placement_name.c_str(), asked / std::max(other_one, 1e-9), asked, other_one);
    }
    if (repeat > 1) {
      std::printf("median of %d runs:", repeat);
      if (!one_us.empty())
        std::printf(" one process %.0f us per tick (%.2fx real time)", median(one_us), median(one_rt));
      if (!three_us.empty())
        std::printf("%s three processes %.0f us per tick (%.2fx real time)", one_us.empty() ? "" : ";",
                    median(three_us), median(three_rt));
      if (!one_us.empty() && !three_us.empty())
        std::printf("; three processes add %.0f us a tick", median(three_us) - median(one_us));
      std::printf("\n");
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-bench-walk: %s\n", e.what());
    return 1;
  }
}
