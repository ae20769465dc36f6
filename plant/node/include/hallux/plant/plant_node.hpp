#pragma once
// hallux-plant's loop on an LCM bus: publish ROBOT_STATE for tick k, take
// JOINT_COMMAND for tick k, integrate, repeat.  Works on any LCM provider
// (udpm between processes, memq:// inside one process).

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <string>

#include "hallux/joint_command_t.hpp"
#include "hallux/plant/command_check.hpp"
#include "hallux/plant/plant.hpp"
#include "hallux/sim_control_t.hpp"

namespace hallux::plant {

struct PlantNodeOptions {
  bool realtime = false;            // false: lockstep (deterministic)
  double duration = 10.0;           // s of simulated time; <= 0 runs until stopped
  double resend_after = 0.05;       // s of wall time before ROBOT_STATE is re-published
  double peer_timeout = 5.0;        // s of wall time without a command before giving up
  double fall_height = 0.3;         // m, root below this ends the run ("fell")
  int state_every = 1;              // publish every n-th tick in realtime mode
  std::string state_channel = "ROBOT_STATE";
  std::string command_channel = "JOINT_COMMAND";
  std::string control_channel = "SIM_CONTROL";
  std::string status_channel = "STATUS";
  bool quiet = false;               // no progress lines on stderr
};

// Why a run ended; the process exit code is the enum value.
enum class RunEnd { Finished = 0, Error = 1, PeerSilent = 2, Fell = 3, Stopped = 4 };
const char* to_string(RunEnd end);

class PlantNode {
 public:
  PlantNode(lcm::LCM& lcm, Plant& plant, const RobotPose& initial, const PlantNodeOptions& options);
  ~PlantNode();

  RunEnd run();
  // Safe from a signal handler.
  void request_stop() { stop_requested_ = true; }
  long long rejected_commands() const { return rejected_; }
  long long deadline_misses() const { return deadline_misses_; }
  const std::string& last_error() const { return last_error_; }

 private:
  void on_command(const lcm::ReceiveBuffer*, const std::string&, const joint_command_t* cmd);
  void on_control(const lcm::ReceiveBuffer*, const std::string&, const sim_control_t* msg);
  void publish_state();
  void publish_status(int8_t level, const std::string& code, const std::string& message);
  bool step_with_command();
  RunEnd check_end() const;
  RunEnd run_lockstep();
  RunEnd run_realtime();

  lcm::LCM& lcm_;
  Plant& plant_;
  RobotPose initial_;
  PlantNodeOptions options_;
  CommandChecker checker_;
  lcm::Subscription* command_sub_ = nullptr;
  lcm::Subscription* control_sub_ = nullptr;
  joint_command_t command_;        // latest valid command
  bool have_command_ = false;      // a valid command for the current tick (lockstep) / ever (realtime)
  long long rejected_ = 0;
  long long deadline_misses_ = 0;
  bool paused_ = false;
  bool stop_from_bus_ = false;
  std::string last_error_;
  std::atomic<bool> stop_requested_{false};
};

}  // namespace hallux::plant
