// The real programs on a 2x2 sweep of short walks (both models x two step
// lengths, two steps each): run with --jobs 2, and through --emit-commands
// | GNU parallel then --collect, the results.csv files are the same; a run
// again resumes (skips what is done); bad input stops before any walk.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hallux/sweep/sweep_collect.hpp"

using namespace hallux::sweep;
namespace fs = std::filesystem;

namespace {

const std::string kBin = std::string(HALLUX_BINARY_DIR) + "/bin/";
const std::string kGrid = "--model toe,flat --grid step_length=0.4,0.5 --set steps=2 --set settle_time=0.5";

struct Exit {
  int code = -1;
  std::string output;
};

// stderr is read too unless the command sends it elsewhere itself.
Exit run(const std::string& command, bool with_stderr = true) {
  Exit e;
  FILE* p = popen((command + (with_stderr ? " 2>&1" : "")).c_str(), "r");
  if (!p) return e;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) e.output += buf;
  const int status = pclose(p);
  e.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return e;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path root() {
  struct Root {
    fs::path path = fs::temp_directory_path() / ("hallux-sweep-run-test-" + std::to_string(::getpid()));
    ~Root() {
      std::error_code ec;
      if (!std::getenv("HALLUX_KEEP_TEST_FILES")) fs::remove_all(path, ec);
    }
  };
  static const Root r;
  fs::create_directories(r.path);
  return r.path;
}

}  // namespace

TEST(SweepRun, ParallelCommandsGiveTheSameResultsAsJobs) {
  ASSERT_EQ(run("command -v parallel").code, 0) << "GNU parallel is not installed (tools/install-deps.sh installs it)";
  const fs::path a = root() / "jobs", b = root() / "parallel";

  const Exit ra = run(kBin + "hallux-sweep " + kGrid + " --jobs 2 --out " + a.string());
  ASSERT_EQ(ra.code, 0) << ra.output;
  EXPECT_NE(ra.output.find("4 walks (2 models x 2 combinations)"), std::string::npos) << ra.output;
  EXPECT_NE(ra.output.find("[4/4]"), std::string::npos) << ra.output;

  const Exit emit =
      run(kBin + "hallux-sweep " + kGrid + " --emit-commands --out " + b.string() + " 2>/dev/null", false);
  ASSERT_EQ(emit.code, 0) << emit.output;
  std::istringstream lines(emit.output);
  int commands = 0;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_EQ(line.rfind(kBin + "hallux-sweep-walk --out " + fs::absolute(b).string() + " --index ", 0), 0u) << line;
    ++commands;
  }
  EXPECT_EQ(commands, 4);
  const Exit rb = run(kBin + "hallux-sweep " + kGrid + " --emit-commands --out " + b.string() +
                      " 2>/dev/null | parallel --will-cite -j2");
  ASSERT_EQ(rb.code, 0) << rb.output;
  const Exit cb = run(kBin + "hallux-sweep --collect " + b.string());
  ASSERT_EQ(cb.code, 0) << cb.output;

  const std::string csv_a = read(a / "results.csv"), csv_b = read(b / "results.csv");
  EXPECT_EQ(csv_a, csv_b);

  // What the walks measured: four rows, in sweep order; short walks of the
  // paper's timing complete, cover about their two steps, and have stances.
  const std::vector<WalkRecord> records = read_records(a.string());
  ASSERT_EQ(records.size(), 4u);
  const char* names[] = {"toe-step_length=0.4", "toe-step_length=0.5", "flat-step_length=0.4", "flat-step_length=0.5"};
  for (int i = 0; i < 4; ++i) {
    const WalkRecord& r = records[i];
    EXPECT_EQ(r.walk.name(), names[i]);
    EXPECT_EQ(r.value("outcome"), "completed") << r.walk.name() << ": " << r.value("message");
    EXPECT_TRUE(r.value("fall_time").empty());
    const double step = i % 2 ? 0.5 : 0.4;
    EXPECT_GT(r.number("distance"), 0.5 * step) << r.walk.name();
    EXPECT_LT(r.number("distance"), 2.5 * step) << r.walk.name();
    EXPECT_LT(r.number("max_slide"), 0.05) << r.walk.name();
    EXPECT_GT(r.number("cost_of_transport"), 0.0) << r.walk.name();
    EXPECT_GT(r.number("com_z_mean"), 0.7) << r.walk.name();
  }
  EXPECT_GT(records[1].number("distance"), records[0].number("distance"));
  if (run("command -v gnuplot").code == 0) {
    EXPECT_TRUE(fs::exists(a / "heatmap-distance.png")) << ra.output;
    EXPECT_TRUE(fs::exists(b / "heatmap-cost_of_transport.png")) << cb.output;
  }
  EXPECT_TRUE(fs::exists(a / "walks" / "toe-step_length=0.4.txt"));
  EXPECT_FALSE(fs::exists(a / "walks" / "toe-step_length=0.4.lcmlog"));  // only with --keep-lcm-logs

  // Resume: nothing to do, then only the walk whose result is gone.
  const Exit again = run(kBin + "hallux-sweep " + kGrid + " --out " + a.string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("4 already done, 0 to run"), std::string::npos) << again.output;
  EXPECT_EQ(read(a / "results.csv"), csv_a);
  fs::remove(result_path(a.string(), "flat-step_length=0.4"));
  EXPECT_EQ(run(kBin + "hallux-sweep " + kGrid + " --emit-commands --out " + a.string() + " 2>/dev/null", false).output,
            kBin + "hallux-sweep-walk --out " + fs::absolute(a).string() +
                " --index 2 --model flat --set steps=2 --set settle_time=0.5 --axis step_length=0.4 --no-lcm-log\n");
  const Exit missing = run(kBin + "hallux-sweep --collect " + a.string());
  EXPECT_NE(missing.output.find("1 walks of the sweep have no result yet: flat-step_length=0.4"), std::string::npos)
      << missing.output;
  const Exit one = run(kBin + "hallux-sweep " + kGrid + " --out " + a.string());
  ASSERT_EQ(one.code, 0) << one.output;
  EXPECT_NE(one.output.find("3 already done, 1 to run"), std::string::npos) << one.output;
  EXPECT_EQ(read(a / "results.csv"), csv_a);
}

TEST(SweepRun, BadInputStopsBeforeAnyWalk) {
  const fs::path out = root() / "bad";
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"--grid step_lenght=0.4,0.5", "unknown key 'step_lenght'"},
      {"--grid step_length=0.4,x", "step_length"},
      {"--grid toe_stiffness=30,,300", "empty value"},
      {"--model toe,foot", "foot"},
      {"--grid push_force=100 --set push_duration=-1", "push_duration > 0"},
      {"--grid terrain=step:1.2", "step:1.2"},
  };
  for (const Case& c : cases) {
    const Exit e = run(kBin + "hallux-sweep " + c.args + " --out " + out.string());
    EXPECT_EQ(e.code, 1) << c.args << ": " << e.output;
    EXPECT_NE(e.output.find("hallux-sweep: "), std::string::npos) << e.output;
    EXPECT_NE(e.output.find(c.message), std::string::npos) << c.args << ": " << e.output;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  const Exit no_out = run(kBin + "hallux-sweep --grid steps=2,3");
  EXPECT_EQ(no_out.code, 1);
  EXPECT_NE(no_out.output.find("--out DIR is required"), std::string::npos) << no_out.output;
  const Exit collect_none = run(kBin + "hallux-sweep --collect " + (root() / "nothing").string());
  EXPECT_EQ(collect_none.code, 1);
  EXPECT_NE(collect_none.output.find("has no walks/ directory"), std::string::npos) << collect_none.output;
}

TEST(SweepRun, InterruptedSweepLeavesNoHalfResults) {
  const fs::path out = root() / "stopped";
  // SIGINT to hallux-sweep 3 s in: it stops the walks under way, which write
  // no result (a resume runs them again), and it ends with 130.  Twenty steps
  // take well over 3 s of wall time at any speed the plant and controller run.
  const Exit e = run("timeout --preserve-status -s INT 3 " + kBin +
                     "hallux-sweep --model toe,flat --set steps=20 --out " + out.string());
  EXPECT_EQ(e.code, 130) << e.output;
  EXPECT_NE(e.output.find("stopped; run the same command again to resume"), std::string::npos) << e.output;
  int results = 0, logs = 0;
  for (const auto& f : fs::directory_iterator(out / "walks")) {
    const std::string ext = f.path().extension().string();
    results += ext == ".result" || ext == ".tmp";
    if (ext == ".txt") {
      ++logs;
      EXPECT_NE(read(f.path()).find("stopped by a signal"), std::string::npos) << f.path();
    }
    EXPECT_NE(ext, ".lcmlog") << f.path();
  }
  EXPECT_EQ(results, 0);
  EXPECT_EQ(logs, 2);
}
