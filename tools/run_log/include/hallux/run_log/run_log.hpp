// A recorded hallux run read straight from its LCM log file (no replay).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "hallux/joint_command_t.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/status_t.hpp"
#include "hallux/walking_plan_t.hpp"

namespace hallux::run_log {

struct Channels {
  std::string state = "ROBOT_STATE";
  std::string command = "JOINT_COMMAND";
  std::string plan = "WALKING_PLAN";
  std::string status = "STATUS";
};

// Which message kinds to keep (decoding a kind that is not needed costs time).
enum Content : unsigned { kStates = 1, kCommands = 2, kPlans = 4, kStatuses = 8, kAll = 15 };

struct RunLog {
  std::string path;
  // Each in strictly ascending tick, one message per tick: the lockstep plant
  // re-sends a state the controller has not answered and the planner and
  // controller answer it again; the first copy is kept.
  std::vector<robot_state_t> states;
  std::vector<joint_command_t> commands;
  std::vector<walking_plan_t> plans;
  std::vector<status_t> statuses;  // every one of the run, in log order
  long long events = 0;            // LCM events in the file, all channels
  long long undecodable = 0;       // events on a known channel that did not decode
  // The run of the first ROBOT_STATE; messages of other runs (two runs
  // recorded from one bus) are left out and counted.
  int64_t run_id = 0;
  long long other_runs = 0;
  // What did not read cleanly, one line each (corrupt or cut-short events,
  // the first undecodable message per channel, other runs); empty for a clean log.
  std::vector<std::string> problems;
};

// Thrown when the file cannot be opened; the message names the file.
struct LogError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads with bounded reads and checked decoding (hallux_lcm_log,
// safe_decode.hpp): a corrupt log gives problems, never a crash.
RunLog read_run_log(const std::string& path, unsigned content = kAll, const Channels& channels = {});

}  // namespace hallux::run_log
