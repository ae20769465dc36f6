#pragma once
// The run a peer of the plant (planner, controller, hold) answers: the one
// it was given (--run-id), or else the run of the first ROBOT_STATE it
// hears.  Messages of other runs are ignored (on_foreign is called once per
// other run, to report it); it also keeps when the plant was last heard and
// whether it has announced the end of its run.

#include <chrono>
#include <cstdint>
#include <functional>
#include <set>
#include <string>

#include "hallux/status_t.hpp"

namespace hallux {

class RunFollower {
 public:
  explicit RunFollower(int64_t run_id = 0) : run_(run_id) {}

  // For ROBOT_STATE: the first one latches the run when none was given.
  bool accept_state(int64_t run_id);
  // For every other channel: the run followed, and with `zero_is_any` also
  // run 0 (messages from clients meant for every run, e.g. FOOTSTEP_PLAN).
  bool accept(int64_t run_id, bool zero_is_any = false);
  // A STATUS of the run: notes the plant's "end".
  void on_status(const status_t& status);

  int64_t run_id() const { return run_; }
  bool heard_plant() const { return heard_; }
  bool plant_ended() const { return ended_; }
  // Wall s since the run's last ROBOT_STATE (or since construction, before one).
  double silent_for() const;
  int64_t last_tick() const { return last_tick_; }
  void heard_tick(int64_t tick) { last_tick_ = tick; }

  // Called once for each other run a message came from.
  std::function<void(int64_t other_run)> on_foreign;

 private:
  void foreign(int64_t run_id);

  int64_t run_;
  bool heard_ = false, ended_ = false;
  int64_t last_tick_ = -1;
  std::chrono::steady_clock::time_point last_heard_ = std::chrono::steady_clock::now();
  std::set<int64_t> foreign_;
};

// The line a peer reports for another run on its bus.
std::string other_run_text(int64_t other_run, int64_t own_run);

}  // namespace hallux
