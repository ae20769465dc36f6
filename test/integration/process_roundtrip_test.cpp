// hallux-plant and hallux-hold as two processes on real UDP multicast, in a
// private network namespace (tools/hallux), recorded by lcm-logger.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "hallux/joint_command_t.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/plant/plant_node.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/status_t.hpp"
#include "hold_node.hpp"

namespace hallux {
namespace {

namespace fs = std::filesystem;
constexpr long long kRunId = 31337;

struct LogContents {
  std::map<int64_t, std::vector<uint8_t>> states;  // first copy per tick
  std::map<int64_t, int> commands;                 // count per tick
};

LogContents read_log(const std::string& path) {
  LogContents out;
  lcm::LogFile log(path, "r");
  EXPECT_TRUE(log.good()) << path;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    if (e->channel == "ROBOT_STATE") {
      robot_state_t s;
      s.decode(e->data, 0, e->datalen);
      const auto* b = static_cast<const uint8_t*>(e->data);
      out.states.emplace(s.tick, std::vector<uint8_t>(b, b + e->datalen));
    } else if (e->channel == "JOINT_COMMAND") {
      joint_command_t c;
      c.decode(e->data, 0, e->datalen);
      ++out.commands[c.tick];
    }
  }
  return out;
}

// The same run inside one process over memq://, for comparison.
std::map<int64_t, std::vector<uint8_t>> in_process_states(double seconds) {
  lcm::LCM lcm("memq://");
  const model::RobotModel model = model::load_urdf(std::string(HALLUX_SOURCE_DIR) + "/plant/models/atlas_v3_toe.urdf");
  plant::Plant plant(model, {});
  tools::HoldNode hold(lcm, model);
  std::map<int64_t, std::vector<uint8_t>> states;
  struct Sink {
    std::map<int64_t, std::vector<uint8_t>>* states;
    void on(const lcm::ReceiveBuffer* r, const std::string&) {
      robot_state_t s;
      s.decode(r->data, 0, r->data_size);
      const auto* b = static_cast<const uint8_t*>(r->data);
      states->emplace(s.tick, std::vector<uint8_t>(b, b + r->data_size));
    }
  } sink{&states};
  lcm.subscribe("ROBOT_STATE", &Sink::on, &sink);
  plant::PlantNodeOptions options;
  options.duration = seconds;
  options.quiet = true;
  options.run_id = kRunId;  // the processes' too: every state carries it
  plant::PlantNode node(lcm, plant, model::solve_standing_pose(model, {}).pose, options);
  EXPECT_EQ(node.run(), plant::RunEnd::Finished);
  return states;
}

TEST(Processes, LockstepRoundTripOverUdpMulticastMatchesInProcessRun) {
  const fs::path dir = fs::temp_directory_path() / ("hallux-roundtrip-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cmd = std::string(HALLUX_SOURCE_DIR) + "/tools/hallux --bin " + HALLUX_BINARY_DIR +
                          "/bin --model toe --duration 1 --run-id " + std::to_string(kRunId) + " --log-dir " +
                          dir.string() + " --log-name run.lcmlog --plant-args --quiet plant hold";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc)) << cmd;
  ASSERT_EQ(WEXITSTATUS(rc), 0) << cmd;
  const LogContents log = read_log((dir / "run.lcmlog").string());

  // Exit 0: the lockstep plant ran all 1000 ticks, each after its command.
  // lcm-logger is a passive UDP observer and may miss a packet on a loaded
  // machine, so the log must hold nearly every state and command, ticks 0..999.
  EXPECT_GE(log.states.size(), 990u);
  EXPECT_EQ(log.states.rbegin()->first, 999);
  EXPECT_GE(log.commands.size(), 990u);

  // Lockstep is deterministic: the processes computed exactly what one process does.
  const auto reference = in_process_states(1.0);
  ASSERT_GE(log.states.size(), 990u);
  for (const auto& [tick, bytes] : log.states) {
    ASSERT_TRUE(reference.count(tick)) << "tick " << tick << " missing in the in-process run";
    ASSERT_TRUE(reference.at(tick) == bytes) << "state of tick " << tick << " differs between runs";
  }
  fs::remove_all(dir);
}

TEST(Processes, PlantWithoutControllerEndsCleanlyWithExitCode2) {
  const fs::path dir = fs::temp_directory_path() / ("hallux-silent-" + std::to_string(::getpid()));
  const std::string cmd = std::string(HALLUX_SOURCE_DIR) + "/tools/hallux --bin " + HALLUX_BINARY_DIR +
                          "/bin --model flat --duration 1 --log-dir " + dir.string() +
                          " --log-name run.lcmlog --plant-args '--quiet --peer-timeout 0.5' plant";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  // the log survives and holds the plant's explanation
  lcm::LogFile log((dir / "run.lcmlog").string(), "r");
  ASSERT_TRUE(log.good());
  bool explained = false;
  while (const lcm::LogEvent* e = log.readNextEvent())
    if (e->channel == "STATUS") {
      status_t s;
      s.decode(e->data, 0, e->datalen);
      if (s.code == "peer_silent" && s.message.find("is the controller running") != std::string::npos) explained = true;
    }
  EXPECT_TRUE(explained);
  fs::remove_all(dir);
}

// Runs a shell command, returns (exit code, combined output).
std::pair<int, std::string> run(const std::string& cmd) {
  std::string out;
  FILE* pipe = ::popen((cmd + " 2>&1").c_str(), "r");
  char buf[512];
  while (pipe && std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int rc = pipe ? ::pclose(pipe) : -1;
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, out};
}

TEST(Processes, PlantRejectsAMalformedUrdfWithOneClearLine) {
  const fs::path bad = fs::temp_directory_path() / ("hallux-bad-" + std::to_string(::getpid()) + ".urdf");
  { std::ofstream(bad) << "<robot name='broken'><link name='a'>\n"; }
  const auto [rc, out] =
      run(std::string(HALLUX_BINARY_DIR) + "/bin/hallux-plant --lcm-url memq:// --model " + bad.string());
  EXPECT_EQ(rc, 1);
  EXPECT_NE(out.find("hallux-plant: " + bad.string() + ": not a valid URDF"), std::string::npos) << out;
  const auto [rc2, out2] =
      run(std::string(HALLUX_BINARY_DIR) + "/bin/hallux-plant --lcm-url memq:// --model /no/such.urdf");
  EXPECT_EQ(rc2, 1);
  EXPECT_NE(out2.find("cannot read URDF '/no/such.urdf'"), std::string::npos) << out2;
  fs::remove(bad);
}

}  // namespace
}  // namespace hallux
