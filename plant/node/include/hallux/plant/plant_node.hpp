#pragma once
// hallux-plant's loop on an LCM bus: publish ROBOT_STATE for tick k, take
// JOINT_COMMAND for tick k, integrate, repeat.  Works on any LCM provider
// (udpm between processes, memq:// inside one process).
//
// With a planner on the bus (wait_for_plan) lockstep also waits for
// WALKING_PLAN(k) before stepping tick k, and state k+1 names plan k as the
// one to answer it with (robot_state_t.plan_tick): the controller keeps
// plans by tick and waits for that one, so every tick uses the same plan
// whatever is lost or late, in one process and across processes alike.  A
// state that got no answer in resend_after s is sent again; that is also
// the planner's cue to send its plans again.
//
// Every message carries the run id; the plant takes commands and plans of
// its own run only, and reports another plant's ROBOT_STATE on the bus.
// Malformed messages are dropped with a STATUS warning (see Inbox).

#include <lcm/lcm-cpp.hpp>

#include <Eigen/Core>
#include <atomic>
#include <string>
#include <vector>

#include "hallux/inbox.hpp"
#include "hallux/joint_command_t.hpp"
#include "hallux/plant/command_check.hpp"
#include "hallux/plant/plant.hpp"
#include "hallux/plant/slide_watch.hpp"
#include "hallux/sim_control_t.hpp"
#include "hallux/walking_plan_t.hpp"
#include "hallux/warning_limiter.hpp"

namespace hallux::plant {

// A push the plant applies by itself at a given time (deterministic, unlike
// a SIM_CONTROL push whose arrival tick depends on the sender).
struct ScheduledPush {
  double time = 0.0;                                // s of simulated time; applied before the tick that starts there
  std::string body;                                 // URDF link; empty = the root (pelvis)
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N, world axes
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // m, body frame
  double duration = 0.1;                            // s
};

struct PlantNodeOptions {
  bool realtime = false;       // false: lockstep (deterministic)
  double duration = 10.0;      // s of simulated time; <= 0 runs until stopped
  double resend_after = 0.05;  // s of wall time before ROBOT_STATE is re-published
  double peer_timeout = 5.0;   // s of wall time without a command before giving up
  // m, root below this above the ground under it ends the run ("fell").
  // Standing, the pelvis is at 0.88 m and walking above 0.84; a robot gone
  // limp passes 0.5 m 20 ms before its collapse (only the feet touch the
  // ground) breaks the integrator, which it did at 0.45 m.
  double fall_height = 0.5;
  int state_every = 1;  // publish every n-th tick in realtime mode
  std::string state_channel = "ROBOT_STATE";
  std::string command_channel = "JOINT_COMMAND";
  std::string control_channel = "SIM_CONTROL";
  std::string status_channel = "STATUS";
  std::string plan_channel = "WALKING_PLAN";
  std::string terrain_channel = "TERRAIN";  // the plant's terrain, sent once before tick 0 unless flat
  bool wait_for_plan = false;               // lockstep: step tick k only after WALKING_PLAN(k) too (see above)
  double slide_limit = 0.05;    // m a foot in planned support may slide before the run ends as a fall; <= 0 off
  double airborne_limit = 0.5;  // s with no foot on the ground (thrown) before the run ends as a fall
  std::vector<ScheduledPush> pushes;
  bool quiet = false;          // no progress lines on stderr
  int64_t run_id = 0;          // this run's id in every message; 0: a fresh random one
  TorqueLimits torque_limits;  // see command_check.hpp
};

// Wall time spent by the node, for benchmarks and the walk runner.
struct PlantNodeTiming {
  double step_seconds = 0.0;     // integrating (Plant::step)
  double state_seconds = 0.0;    // building ROBOT_STATE
  double publish_seconds = 0.0;  // publishing it (over udpm this includes waking the receivers)
  long long states_resent = 0;   // lockstep: states published again after resend_after
};

// Why a run ended; the process exit code is the enum value.
enum class RunEnd { Finished = 0, Error = 1, PeerSilent = 2, Fell = 3, Stopped = 4 };
const char* to_string(RunEnd end);

class PlantNode {
 public:
  PlantNode(lcm::LCM& lcm, Plant& plant, const RobotPose& initial, const PlantNodeOptions& options);
  PlantNode(const PlantNode&) = delete;
  PlantNode& operator=(const PlantNode&) = delete;

  RunEnd run();
  // Safe from a signal handler.
  void request_stop() { stop_requested_ = true; }
  long long rejected_commands() const { return rejected_; }
  long long deadline_misses() const { return deadline_misses_; }
  const std::string& last_error() const { return last_error_; }
  // Why the run ended, one line: "fell at t=... s (pelvis z ... m, below ... m)",
  // "foot slid ... m at t=...", "peer silent ...", "finished at t=...".
  const std::string& end_message() const { return end_message_; }
  const PlantNodeTiming& timing() const { return timing_; }
  int64_t run_id() const { return run_id_; }
  // Torques against the URDF's effort limits (see TorqueLimits).
  const TorqueCounts& torque_counts() const { return torque_counts_; }
  long long messages_dropped() const { return inbox_.dropped(); }
  // Messages of other runs seen (another plant, or its peers, on this bus).
  long long other_run_messages() const { return other_run_messages_; }
  double max_slide() const { return slide_.max_slide(); }
  // walking_plan_t.support of the newest plan (-1 before any).
  int plan_support() const { return plan_support_; }

 private:
  void on_command(const joint_command_t& cmd);
  void on_control(const sim_control_t& msg);
  void on_plan(const walking_plan_t& msg);
  bool own_run(int64_t run_id, const std::string& channel);
  bool inputs_ready() const;
  void apply_scheduled_pushes();
  void publish_state();
  void publish_status(int8_t level, const std::string& code, const std::string& message);
  bool step_with_command();
  RunEnd check_end() const;
  double pelvis_height() const;  // m above the terrain under the pelvis
  bool airborne() const { return plant_.time() - last_contact_time_ > options_.airborne_limit; }
  RunEnd run_lockstep();
  RunEnd run_realtime();

  lcm::LCM& lcm_;
  Plant& plant_;
  RobotPose initial_;
  PlantNodeOptions options_;
  CommandChecker checker_;
  int64_t run_id_;
  joint_command_t command_;    // latest valid command
  bool have_command_ = false;  // a valid command for the current tick (lockstep) / ever (realtime)
  long long rejected_ = 0;
  long long deadline_misses_ = 0;
  bool paused_ = false;
  bool stop_from_bus_ = false;
  std::string last_error_;
  std::string end_message_;
  std::string slide_message_;    // set when a support foot slid too far
  std::vector<int> push_links_;  // per scheduled push
  SlideWatch slide_;
  int64_t plan_tick_ = -1;          // tick of the newest WALKING_PLAN
  double last_contact_time_ = 0.0;  // s, when a foot last touched the ground (from the states published)
  int plan_support_ = -1;
  PlantNodeTiming timing_;
  TorqueCounts torque_counts_;
  long long other_run_messages_ = 0;
  WarningLimiter warnings_;
  std::atomic<bool> stop_requested_{false};
  Inbox inbox_;  // last: its handlers use everything above
};

}  // namespace hallux::plant
