#pragma once
// Watches the in-process bus: a TickRecord per tick (ROBOT_STATE, first copy,
// with the support of the same tick's WALKING_PLAN), and a progress line
// every simulated second on stderr.

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <vector>

#include "hallux/robot_state_t.hpp"
#include "hallux/walk/walk_result.hpp"
#include "hallux/walking_plan_t.hpp"

namespace hallux::walk {

class TickRecorder {
 public:
  TickRecorder(lcm::LCM& lcm, bool keep_records, bool progress, double duration);
  ~TickRecorder();
  TickRecorder(const TickRecorder&) = delete;
  TickRecorder& operator=(const TickRecorder&) = delete;

  std::vector<TickRecord>& records() { return records_; }
  double seconds() const { return seconds_; }  // wall time spent here

 private:
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* msg);
  void on_plan(const lcm::ReceiveBuffer*, const std::string&, const walking_plan_t* msg);
  void progress(const robot_state_t& msg);

  lcm::LCM& lcm_;
  bool keep_, progress_;
  double duration_;
  lcm::Subscription* state_sub_ = nullptr;
  lcm::Subscription* plan_sub_ = nullptr;
  std::vector<TickRecord> records_;
  long long last_tick_ = -1;
  int support_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double seconds_ = 0.0;
};

}  // namespace hallux::walk
