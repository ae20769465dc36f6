// tools/hallux --placement: where each process runs and at which priority.
// The launcher starts stand-in programs that write down the CPUs they may
// use and their niceness, so the placement is read from the processes
// themselves, not from the script's text.
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace hallux {
namespace {

namespace fs = std::filesystem;

// What one stand-in wrote: its allowed CPUs and its niceness.
struct Placement {
  std::set<int> cpus;
  int nice = 0;
};

std::set<int> parse_cpu_list(const std::string& list) {  // "0-2,5"
  std::set<int> cpus;
  std::stringstream in(list);
  std::string part;
  while (std::getline(in, part, ',')) {
    const auto dash = part.find('-');
    const int a = std::stoi(part.substr(0, dash));
    const int b = dash == std::string::npos ? a : std::stoi(part.substr(dash + 1));
    for (int c = a; c <= b; ++c) cpus.insert(c);
  }
  return cpus;
}

std::set<int> own_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  EXPECT_EQ(::sched_getaffinity(0, sizeof(set), &set), 0);
  std::set<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cpus.insert(c);
  return cpus;
}

// Runs tools/hallux on stand-ins for the plant, the controller and the
// logger; returns what each wrote.
std::map<std::string, Placement> run_launcher(const std::string& placement) {
  const fs::path dir = fs::temp_directory_path() / ("hallux-placement-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "bin");
  for (const std::string name : {"plant", "controller", "logger"}) {
    const fs::path program = dir / "bin" / ("hallux-" + name);
    std::ofstream f(program);
    f << "#!/bin/sh\n"
      << "{ sed -n 's/^Cpus_allowed_list:[[:space:]]*//p' /proc/self/status; nice; } > '" << (dir / name).string()
      << "'\n"
      // The plant ends the run; the others wait for the launcher to stop them.
      << (name == "plant" ? "exit 0\n" : "exec sleep 30\n");
    f.close();
    fs::permissions(program, fs::perms::owner_all);
  }
  const std::string cmd = std::string(HALLUX_SOURCE_DIR) + "/tools/hallux --host-bus --lcm-url memq:// --bin " +
                          (dir / "bin").string() + " --log-dir " + dir.string() + " --placement " + placement +
                          " plant controller > " + (dir / "out.txt").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << cmd;
  std::map<std::string, Placement> found;
  for (const std::string name : {"plant", "controller", "logger"}) {
    std::ifstream in(dir / name);
    std::string list;
    Placement p;
    if (!std::getline(in, list) || !(in >> p.nice)) {
      ADD_FAILURE() << name << " did not start or wrote nothing";
      continue;
    }
    p.cpus = parse_cpu_list(list);
    found[name] = p;
  }
  fs::remove_all(dir);
  return found;
}

TEST(LauncherPlacement, ControllerGetsACpuOfItsOwnAndTheLoggerALowerPriority) {
  const std::set<int> mine = own_cpus();
  if (mine.size() < 2) GTEST_SKIP() << "one CPU: nothing to place";
  const std::string pin = "taskset -c " + std::to_string(*mine.rbegin()) + " true 2>/dev/null";
  if (std::system(pin.c_str()) != 0) GTEST_SKIP() << "taskset cannot pin here: the launcher leaves placement off";
  const std::map<std::string, Placement> p = run_launcher("auto");
  ASSERT_EQ(p.size(), 3u);
  const Placement& controller = p.at("controller");
  const Placement& plant = p.at("plant");
  const Placement& logger = p.at("logger");
  ASSERT_EQ(controller.cpus.size(), 1u);
  const int own = *controller.cpus.begin();
  EXPECT_EQ(own, *mine.rbegin()) << "the controller takes the last allowed CPU";
  std::set<int> rest = mine;
  rest.erase(own);
  EXPECT_EQ(plant.cpus, rest) << "the plant shares the other CPUs";
  EXPECT_EQ(logger.cpus, rest);
  const int nice = ::getpriority(PRIO_PROCESS, 0);  // the test's own: the launcher inherits it
  EXPECT_EQ(plant.nice, nice);
  EXPECT_EQ(controller.nice, nice);
  EXPECT_EQ(logger.nice, std::min(nice + 5, 19));
}

TEST(LauncherPlacement, OffLeavesEveryProcessToTheScheduler) {
  const std::set<int> mine = own_cpus();
  const int nice = ::getpriority(PRIO_PROCESS, 0);
  const std::map<std::string, Placement> p = run_launcher("off");
  ASSERT_EQ(p.size(), 3u);
  for (const auto& [name, placement] : p) {
    EXPECT_EQ(placement.cpus, mine) << name;
    EXPECT_EQ(placement.nice, nice) << name;
  }
}

}  // namespace
}  // namespace hallux
