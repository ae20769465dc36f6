// hallux-sweep-walk: one walk of a sweep.  Runs it in one process (as
// hallux-walk does), analyses its log with hallux-walk-report's library, and
// writes OUT/walks/NAME.result (and NAME.txt, the walk's own output; NAME.lcmlog
// unless --no-lcm-log).  hallux-sweep runs it, or prints it with --emit-commands.
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "hallux/sweep/sweep_collect.hpp"
#include "hallux/walk/walk_runner.hpp"
#include "hallux/walk_report/model_run.hpp"

namespace fs = std::filesystem;
using namespace hallux;

namespace {
plant::PlantNode* g_node = nullptr;
std::atomic<bool> g_stopped{false};
void on_signal(int) {
  g_stopped = true;
  if (g_node) g_node->request_stop();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hallux-sweep-walk: one walk of a hallux-sweep: runs it, analyses its log, writes\n"
      "OUT/walks/NAME.result (key = value lines), NAME.txt (the walk's output) and NAME.lcmlog.\n"
      "NAME is the model and the --axis settings. Keys: see hallux-sweep --help.\n"
      "Exit codes: 0 a result was written (whether the robot walked or fell), 1 bad input or error,\n"
      "130 stopped by a signal (no result: the walk runs again on resume)."};
  std::string out_dir, model;
  int index = 0;
  std::vector<std::string> fixed, axes;
  bool no_lcm_log = false, quiet = false;
  app.add_option("--out", out_dir, "the sweep's directory")->required();
  app.add_option("--index", index, "the walk's place in the sweep (results.csv's row order)")->capture_default_str();
  app.add_option("--model", model, "flat, toe, or a URDF path")->required();
  app.add_option("--set", fixed, "KEY=VALUE every walk of the sweep has; repeatable");
  app.add_option("--axis", axes, "KEY=VALUE of a grid axis (names the walk); repeatable");
  app.add_flag("--no-lcm-log", no_lcm_log, "delete the walk's LCM log once it is analysed");
  app.add_flag("--quiet", quiet, "no summary line on stdout when the walk has its result (errors still go to stderr)");
  CLI11_PARSE(app, argc, argv);

  sweep::WalkSpec spec;
  walk::WalkOptions options;
  try {
    spec.index = index;
    spec.model = model;
    for (const std::string& s : fixed) spec.fixed.push_back(sweep::parse_setting(s, "--set"));
    for (const std::string& s : axes) spec.axes.push_back(sweep::parse_setting(s, "--axis"));
    options = sweep::walk_options(model, spec.settings());
    fs::create_directories(sweep::walks_dir(out_dir));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-sweep-walk: %s\n", e.what());
    return 1;
  }
  const std::string name = spec.name();
  const fs::path base = fs::path(sweep::walks_dir(out_dir)) / name;
  const std::string text_log = base.string() + ".txt";
  const std::string lcm_log = base.string() + (no_lcm_log ? ".lcmlog.tmp" : ".lcmlog");

  // Everything the walk prints goes to its text log; one line to the caller.
  std::fflush(stdout);
  std::fflush(stderr);
  const int caller = dup(STDOUT_FILENO), caller_error = dup(STDERR_FILENO);
  FILE* log = std::fopen(text_log.c_str(), "w");
  if (!log || caller < 0 || caller_error < 0) {
    std::fprintf(stderr, "hallux-sweep-walk: cannot write '%s'\n", text_log.c_str());
    return 1;
  }
  dup2(fileno(log), STDOUT_FILENO);
  dup2(fileno(log), STDERR_FILENO);
  FILE* summary = fdopen(caller, "w");
  FILE* caller_err = fdopen(caller_error, "w");
  auto fail = [&](const std::string& what) {
    std::fprintf(stderr, "hallux-sweep-walk: %s\n", what.c_str());
    std::fflush(stderr);
    std::fprintf(caller_err, "hallux-sweep-walk: %s: %s (see %s)\n", name.c_str(), what.c_str(), text_log.c_str());
    std::fclose(caller_err);
    std::fclose(summary);
    return 1;
  };
  std::printf("hallux-sweep-walk: %s, walk %d of the sweep in %s\n", name.c_str(), index, out_dir.c_str());
  for (const sweep::Setting& s : spec.settings()) std::printf("  %s = %s\n", s.first.c_str(), s.second.c_str());
  std::fflush(stdout);

  const auto t0 = std::chrono::steady_clock::now();
  try {
    options.log_path = lcm_log;
    options.quiet = false;
    options.record_ticks = false;
    options.on_running = [](plant::PlantNode* node) {
      g_node = node;
      std::signal(SIGINT, on_signal);
      std::signal(SIGTERM, on_signal);
    };
    const walk::WalkResult r = walk::run_walk(options);
    if (g_stopped) {
      if (no_lcm_log) fs::remove(lcm_log);
      std::printf("hallux-sweep-walk: stopped by a signal at t=%.3f s; no result written\n", r.end_time);
      return 130;
    }
    std::fflush(stderr);
    std::printf("hallux-walk: %s: %s\n", walk::to_string(r.end), r.message.c_str());
    for (const planner::StepAdjustment& a : r.step_adjustments)
      std::printf("step adjusted at t=%.3f s: ICP %.3f m off, step %d moved (%+.3f, %+.3f) m\n", a.t,
                  a.icp_error.norm(), a.step, a.shift.x(), a.shift.y());
    const walk_report::ModelRun run = walk_report::analyse_log(model, lcm_log, {}, "--log");
    const sweep::WalkRecord record = sweep::make_record(spec, r, run.metrics);
    if (g_stopped) return fail("stopped by a signal while analysing; no result written");
    sweep::write_record(record, sweep::result_path(out_dir, name));
    if (no_lcm_log) fs::remove(lcm_log);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("hallux-sweep-walk: result written in %.1f s wall\n", wall);
    if (!quiet)
      std::fprintf(summary, "%s: %s%s, distance %s m, CoT %s (%.1f s)\n", name.c_str(), record.value("outcome").c_str(),
                   record.value("fall_time").empty() ? "" : (" at t=" + record.value("fall_time") + " s").c_str(),
                   record.value("distance").c_str(),
                   record.value("cost_of_transport").empty() ? "-" : record.value("cost_of_transport").c_str(), wall);
    std::fclose(summary);
    std::fclose(caller_err);
    return 0;
  } catch (const std::exception& e) {
    std::error_code ec;
    if (no_lcm_log) fs::remove(lcm_log, ec);
    return fail(e.what());
  }
}
