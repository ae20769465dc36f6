// hallux-plant and hallux-controller as two processes on UDP multicast in a
// private network namespace (tools/hallux), recorded by lcm-logger.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "hallux/joint_command_t.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/status_t.hpp"

namespace hallux {
namespace {

namespace fs = std::filesystem;

TEST(ControllerProcess, StandsThreeSecondsAcrossProcesses) {
  for (const std::string model : {"toe", "flat"}) {
    const fs::path dir = fs::temp_directory_path() / ("hallux-ctrl-" + model + "-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string cmd = std::string(HALLUX_SOURCE_DIR) + "/tools/hallux --bin " + HALLUX_BINARY_DIR +
                            "/bin --model " + model + " --duration 3 --log-dir " + dir.string() +
                            " --log-name run.lcmlog --plant-args --quiet plant controller";
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc)) << cmd;
    ASSERT_EQ(WEXITSTATUS(rc), 0) << cmd;

    lcm::LogFile log((dir / "run.lcmlog").string(), "r");
    ASSERT_TRUE(log.good());
    std::map<int64_t, robot_state_t> states;
    std::map<int64_t, int> commands;
    int solve_reports = 0, failures = 0;
    while (const lcm::LogEvent* e = log.readNextEvent()) {
      if (e->channel == "ROBOT_STATE") {
        robot_state_t s;
        s.decode(e->data, 0, e->datalen);
        states.emplace(s.tick, s);
      } else if (e->channel == "JOINT_COMMAND") {
        joint_command_t c;
        c.decode(e->data, 0, e->datalen);
        EXPECT_EQ(c.source, "hallux-controller");
        ++commands[c.tick];
      } else if (e->channel == "STATUS") {
        status_t s;
        s.decode(e->data, 0, e->datalen);
        if (s.process != "hallux-controller") continue;
        if (s.code == "qp" && s.solve_time_us > 0) ++solve_reports;
        if (s.code == "qp_failed" || s.level >= status_t::ERROR) ++failures;
      }
    }
    // Exit 0 means the lockstep plant finished all 3000 ticks, each one only
    // after its command arrived.  lcm-logger is a passive UDP observer that can
    // miss a packet on a loaded machine (seen: 1 of 3000), so the log must hold
    // nearly all of them, not necessarily every one.
    EXPECT_GE(states.size(), 2970u) << model;
    EXPECT_EQ(states.rbegin()->first, 2999) << model;
    EXPECT_GE(commands.size(), 2970u) << model;
    for (const auto& [tick, count] : commands) EXPECT_LT(tick, 3000) << model << ": command for a tick never run";
    EXPECT_EQ(failures, 0) << model;
    EXPECT_GE(solve_reports, 25) << model << ": STATUS every 100 ticks carries the QP time";
    const robot_state_t& first = states.begin()->second;
    const robot_state_t& last = states.rbegin()->second;
    EXPECT_LT(std::abs(last.base_position[2] - first.base_position[2]), 0.02) << model;
    EXPECT_LT(std::hypot(last.com[0] - first.com[0], last.com[1] - first.com[1]), 0.01) << model;
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace hallux
