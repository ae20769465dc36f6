#pragma once
// Watches the in-process bus: a TickRecord per tick (ROBOT_STATE, first copy,
// with the support of the same tick's WALKING_PLAN), and a progress line
// every simulated second on stderr.

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <vector>

#include "hallux/inbox.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/walk/walk_result.hpp"
#include "hallux/walking_plan_t.hpp"

namespace hallux::walk {

class TickRecorder {
 public:
  TickRecorder(lcm::LCM& lcm, bool keep_records, bool progress, double duration);
  TickRecorder(const TickRecorder&) = delete;
  TickRecorder& operator=(const TickRecorder&) = delete;

  std::vector<TickRecord>& records() { return records_; }
  double seconds() const { return seconds_; }  // wall time spent here

 private:
  void on_state(const robot_state_t& msg);
  void on_plan(const walking_plan_t& msg);
  void progress(const robot_state_t& msg);

  bool keep_, progress_;
  double duration_;
  std::vector<TickRecord> records_;
  long long last_tick_ = -1;
  int support_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double seconds_ = 0.0;
  Inbox inbox_;  // last: its handlers use everything above
};

}  // namespace hallux::walk
