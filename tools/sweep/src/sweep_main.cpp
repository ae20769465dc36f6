// hallux-sweep: a grid of walks, each one hallux-sweep-walk process (N at a
// time), gathered into results.csv and heatmaps; or the commands to run them
// elsewhere (--emit-commands), or the gathering alone (--collect).
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "hallux/planner/config_file.hpp"
#include "hallux/sweep/job_runner.hpp"
#include "hallux/sweep/sweep_collect.hpp"
#include "hallux/sweep/sweep_grid.hpp"
#include "hallux/walk_report/walk_plots.hpp"

namespace fs = std::filesystem;
using namespace hallux;

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

// hallux-sweep-walk beside this program.
std::string walk_program() {
  char self[4096] = {0};
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n <= 0) throw sweep::SweepError("cannot find its own executable (/proc/self/exe)");
  const fs::path p = fs::path(std::string(self, n)).parent_path() / "hallux-sweep-walk";
  if (::access(p.c_str(), X_OK) != 0)
    throw sweep::SweepError("'" + p.string() + "' is missing: build the hallux-sweep-walk target");
  return p.string();
}

std::string minutes(double s) {
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else
    std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return buf;
}

// The gathering, shared by a finished run and --collect: results.csv and the
// figures; a note for each walk of DIR/sweep.txt without a result.
int collect(const std::string& out_dir) {
  const std::vector<sweep::WalkRecord> records = sweep::read_records(out_dir);
  const std::vector<std::string> missing = sweep::missing_walks(out_dir, records);
  const std::string csv = (fs::path(out_dir) / "results.csv").string();
  sweep::write_results_csv(csv, records);
  std::printf("hallux-sweep: %zu walk results in %s\n", records.size(), csv.c_str());
  if (!missing.empty()) {
    std::printf("hallux-sweep: %zu walks of the sweep have no result yet:", missing.size());
    for (const std::string& m : missing) std::printf(" %s", m.c_str());
    std::printf("\n");
  }
  const sweep::HeatmapResult h = sweep::write_heatmaps(out_dir, records, walk_report::png_terminal());
  for (const std::string& f : h.figures) std::printf("  %s\n", f.c_str());
  for (const std::string& n : h.notes) std::printf("hallux-sweep: note: %s\n", n.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The planner's keys, wrapped like the rest of the text.
  std::string gait_keys;
  size_t line = 0;
  for (const std::string& k : planner::parameter_names()) {
    if (!gait_keys.empty()) gait_keys += line + k.size() > 90 ? ",\n  " : ", ";
    if (line + k.size() > 90) line = 0;
    gait_keys += k;
    line += k.size() + 2;
  }
  CLI::App app{
      "hallux-sweep: runs a grid of walks (every model with every combination of the --grid values),\n"
      "each in its own hallux-sweep-walk process, and maps them: OUT/results.csv (one row per walk:\n"
      "outcome, distance, fall time, slide, the report's knee, CoM and stance numbers, work and cost\n"
      "of transport) and OUT/heatmap-METRIC.png (models side by side over the first two axes).\n"
      "Each walk leaves OUT/walks/NAME.txt (its output) and NAME.result; walks with a result are\n"
      "skipped when the sweep is run again (resume). OUT/sweep.txt lists the walks.\n"
      "Keys (--grid, --set): toe_stiffness, toe_damping, friction (plant); push_force [N],\n"
      "push_direction [deg, 0 forward, 90 left], push_time [s, 4.0], push_duration [s, 0.2];\n"
      "step_height [m, negative a drop] from step_x [m, 1.25], or terrain (a --terrain spec);\n"
      "duration, settle_time [s]; a gait key or gait.KEY:\n  " +
      gait_keys +
      ";\na controller parameter or controller.KEY (walking.k_icp, ...; hallux-walk --controller-params).\n"
      "Example: hallux-sweep --grid step_length=0.4,0.6,0.8 --grid toe_stiffness=30,300 --out sweep1\n"
      "Exit codes: 0 every walk has a result, 1 bad input or a walk without a result, 130 stopped."};
  std::string models_text = "toe,flat", out_dir, collect_dir;
  std::vector<std::string> grid, fixed;
  int jobs = 0;
  bool emit = false, keep_lcm_logs = false;
  app.add_option("--model", models_text, "models, comma-separated: flat, toe or URDF paths")->capture_default_str();
  app.add_option("--grid", grid,
                 "KEY=V1,V2,...: an axis of the grid; repeatable (the first two are the heatmaps' x and y)");
  app.add_option("--set", fixed, "KEY=VALUE for every walk; repeatable");
  app.add_option("--jobs", jobs, "walks at a time (0 = one per core)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--out", out_dir, "the sweep's directory (created; a sweep run again there resumes)");
  app.add_flag("--emit-commands", emit,
               "print one shell command per walk still without a result and run no walk (for GNU parallel or a "
               "job array; then --collect OUT); writes OUT/sweep.txt");
  app.add_flag("--keep-lcm-logs", keep_lcm_logs,
               "keep each walk's LCM log (OUT/walks/NAME.lcmlog, ~3.5 MB per simulated s) for hallux-walk-report "
               "or hallux-render");
  app.add_option("--collect", collect_dir,
                 "gather OUT/walks/*.result into OUT/results.csv and the heatmaps; run nothing");
  CLI11_PARSE(app, argc, argv);

  try {
    if (!collect_dir.empty()) {
      if (!grid.empty() || !fixed.empty() || !out_dir.empty() || emit)
        throw sweep::SweepError(
            "--collect DIR takes no --grid, --set, --out or --emit-commands: the walks' "
            "result files say what they were");
      return collect(collect_dir);
    }
    if (out_dir.empty()) throw sweep::SweepError("--out DIR is required (where the walks and results go)");
    const std::vector<std::string> models = sweep::parse_models(models_text);
    std::vector<sweep::Axis> axes;
    for (const std::string& g : grid) axes.push_back(sweep::parse_axis(g));
    std::vector<sweep::Setting> settings;
    for (const std::string& s : fixed) settings.push_back(sweep::parse_setting(s, "--set"));
    const std::vector<sweep::WalkSpec> walks = sweep::expand(models, axes, settings);
    const std::string out = fs::absolute(out_dir).lexically_normal().string();
    fs::create_directories(sweep::walks_dir(out));
    const std::string program = walk_program();
    sweep::write_sweep_list(out, walks, sweep::build_fingerprint(program));

    std::vector<sweep::Job> pending;
    std::vector<const sweep::WalkSpec*> pending_walks;
    size_t emitted = 0;
    for (const sweep::WalkSpec& w : walks) {
      if (fs::exists(sweep::result_path(out, w.name()))) continue;
      std::vector<std::string> argv_ = {program};
      for (const std::string& a : sweep::walk_arguments(out, w, keep_lcm_logs)) argv_.push_back(a);
      if (emit) {
        std::printf("%s\n", sweep::shell_line(argv_).c_str());
        ++emitted;
        continue;
      }
      argv_.push_back("--quiet");
      pending.push_back({argv_});
      pending_walks.push_back(&w);
    }
    if (emit) {
      std::fprintf(stderr,
                   "hallux-sweep: %zu of %zu walks to run (the others have results); then hallux-sweep "
                   "--collect %s\n",
                   emitted, walks.size(), out.c_str());
      return 0;
    }
    if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::printf(
        "hallux-sweep: %zu walks (%zu models x %zu combinations) in %s; %zu already done, %zu to run, "
        "%d at a time\n",
        walks.size(), models.size(), walks.size() / models.size(), out.c_str(), walks.size() - pending.size(),
        pending.size(), jobs);
    std::fflush(stdout);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const auto t0 = std::chrono::steady_clock::now();
    size_t done = 0;
    std::vector<std::string> failed;
    sweep::run_jobs(
        pending, jobs,
        [&](size_t i, int status, double wall) {
          ++done;
          const sweep::WalkSpec& w = *pending_walks[i];
          const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const double eta = elapsed / done * (pending.size() - done);
          std::string what;
          if (status == 0) {
            try {
              const sweep::WalkRecord r = sweep::read_record(sweep::result_path(out, w.name()));
              what = r.value("outcome");
              if (!r.value("fall_time").empty()) what += " at t=" + r.value("fall_time") + " s";
              what += ", distance " + r.value("distance") + " m";
            } catch (const std::exception& e) {
              what = std::string("result unreadable: ") + e.what();
              failed.push_back(w.name());
            }
          } else {
            what = g_stop ? std::string("stopped") : "no result (exit " + std::to_string(status) + ")";
            what += ": see " + (fs::path(sweep::walks_dir(out)) / (w.name() + ".txt")).string();
            failed.push_back(w.name());
          }
          std::printf("[%zu/%zu] %s: %s (%.1f s)%s\n", done, pending.size(), w.name().c_str(), what.c_str(), wall,
                      done < pending.size() ? ("; about " + minutes(eta) + " left").c_str() : "");
          std::fflush(stdout);
        },
        &g_stop);
    if (g_stop) {
      std::fprintf(stderr, "hallux-sweep: stopped; run the same command again to resume\n");
      return 130;
    }
    collect(out);
    if (!failed.empty()) {
      std::fprintf(stderr, "hallux-sweep: %zu walks gave no result (see their .txt logs):", failed.size());
      for (const std::string& f : failed) std::fprintf(stderr, " %s", f.c_str());
      std::fprintf(stderr, "\n");
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-sweep: %s\n", e.what());
    return 1;
  }
}
