// How the planner and the controller end: on the plant's end of its run,
// or after a long silence with a message, never silently mid-run.  The
// planner stopped (SIGSTOP) for 4 s and continued: every process rides it
// out and the run ends in the same state as without the stall.  A peer that
// never hears a plant says what to check; one whose plant is killed says so
// and exits with code 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "hallux/walk/walk_runner.hpp"
#include "walk_test_support.hpp"

namespace hallux {
namespace {

constexpr double kSeconds = 3.0;

// A shell command in the background; wait() gives its exit code.
class Background {
 public:
  explicit Background(const std::string& cmd) {
    pid_ = ::fork();
    if (pid_ == 0) {
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~Background() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGTERM);
      wait();
    }
  }
  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    waited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  bool waited_ = false;
};

// The pid of the process whose command line matches `pattern` (pgrep -f), or
// 0.  Write the pattern so it does not match itself (e.g. "[h]allux"): the
// shell that runs pgrep has it on its command line.
pid_t find_process(const std::string& pattern) {
  const auto [rc, out] = test::run_command("pgrep -f -- '" + pattern + "'");
  return rc == 0 ? static_cast<pid_t>(std::stol(out)) : 0;
}

TEST(Lifecycle, PlannerStoppedForFourSecondsThenContinuedEndsInTheSameState) {
  const test::fs::path dir = test::scratch_dir("sigstop");
  walk::WalkOptions o;
  o.duration = kSeconds;
  o.record_ticks = false;
  o.final_state_path = (dir / "reference.txt").string();
  ASSERT_STREQ(walk::to_string(walk::run_walk(o).end), "completed");

  const std::string run_id = std::to_string(100000 + ::getpid());
  const std::string out = (dir / "out.txt").string();
  Background run(test::launcher("toe", kSeconds, dir, "--fall-height 0.5 --final-state " + (dir / "final.txt").string(),
                                "--run-id " + run_id) +
                 " > " + out + " 2>&1");
  pid_t planner = 0;
  for (int i = 0; i < 200 && !planner; ++i) {
    planner = find_process("[h]allux-planner .*--run-id " + run_id);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_GT(planner, 0) << "the planner did not start";
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));  // into the run
  ASSERT_EQ(::kill(planner, SIGSTOP), 0);
  std::this_thread::sleep_for(std::chrono::seconds(4));
  ASSERT_EQ(::kill(planner, SIGCONT), 0);
  const int rc = run.wait();
  const std::string text = test::read_text(out);
  ASSERT_EQ(rc, 0) << text;
  EXPECT_EQ(test::read_text(dir / "final.txt"), test::read_text(dir / "reference.txt")) << text;
  EXPECT_NE(text.find("hallux-controller: the plant ended its run"), std::string::npos) << text;
  EXPECT_NE(text.find("hallux-planner: the plant ended its run"), std::string::npos) << text;
  // The stall happened inside the run: the plant sent its state again (every 1 s) while it waited.
  const std::string end = test::plant_end_message((dir / "run.lcmlog").string());
  const size_t at = end.find(" states re-sent");
  ASSERT_NE(at, std::string::npos) << end;
  const size_t from = end.rfind(", ", at);
  EXPECT_GE(std::stoi(end.substr(from + 2, at - from - 2)), 3) << end;
  test::fs::remove_all(dir);
}

TEST(Lifecycle, APeerThatHearsNoPlantSaysWhatToCheck) {
  const auto [rc, out] =
      test::run_command(std::string(HALLUX_SOURCE_DIR) + "/tools/hallux-netns timeout --preserve-status -s TERM 1.5 " +
                        HALLUX_BINARY_DIR + "/bin/hallux-controller --idle-timeout 0.5");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(
      out.find("no ROBOT_STATE heard in 0.5 s on LCM's default URL: is hallux-plant running on the same --lcm-url?"),
      std::string::npos)
      << out;
  EXPECT_NE(out.find("ttl=1"), std::string::npos) << out;
  EXPECT_NE(out.find("ip route get 239.255.76.67"), std::string::npos) << out;
  EXPECT_NE(out.find("hallux-controller: stopped by a signal"), std::string::npos) << out;
}

TEST(Lifecycle, APeerWhosePlantIsKilledSaysSoAndExitsWithCode2) {
  const std::string bin = std::string(HALLUX_BINARY_DIR) + "/bin/";
  const std::string script = bin + "hallux-controller --idle-timeout 1 & c=$!; " + bin +
                             "hallux-plant --duration 100 --quiet & p=$!; sleep 1.5; kill -KILL $p; wait $c; "
                             "echo controller-exit=$?";
  const auto [rc, out] =
      test::run_command(std::string(HALLUX_SOURCE_DIR) + "/tools/hallux-netns sh -c '" + script + "'");
  EXPECT_NE(out.find("controller-exit=2"), std::string::npos) << out;
  EXPECT_NE(out.find("no ROBOT_STATE from the plant (run "), std::string::npos) << out;
  EXPECT_NE(out.find("and no end of its run: it was killed, or the bus to it went away"), std::string::npos) << out;
}

}  // namespace
}  // namespace hallux
