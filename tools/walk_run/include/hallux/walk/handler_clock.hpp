#pragma once
// Wall time a node spends handling one channel, measured from outside the
// node: LCM calls a channel's handlers in the order they subscribed, so a
// mark subscribed before the node's handler and one subscribed after it
// bracket it.  Raw subscriptions: the marks decode nothing.

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <string>

namespace hallux::walk {

class HandlerMark {
 public:
  HandlerMark(lcm::LCM& lcm, const std::string& channel) : lcm_(lcm) {
    sub_ = lcm_.subscribe(channel, &HandlerMark::on_message, this);
  }
  ~HandlerMark() { lcm_.unsubscribe(sub_); }
  HandlerMark(const HandlerMark&) = delete;
  HandlerMark& operator=(const HandlerMark&) = delete;
  std::chrono::steady_clock::time_point last() const { return last_; }

 private:
  void on_message(const lcm::ReceiveBuffer*, const std::string&) { last_ = std::chrono::steady_clock::now(); }
  lcm::LCM& lcm_;
  lcm::Subscription* sub_ = nullptr;
  std::chrono::steady_clock::time_point last_{};
};

// Sums the time between two marks per message (`after` subscribed after the node).
class HandlerClock {
 public:
  HandlerClock(lcm::LCM& lcm, const std::string& channel, const HandlerMark& before) : lcm_(lcm), before_(before) {
    sub_ = lcm_.subscribe(channel, &HandlerClock::on_message, this);
  }
  ~HandlerClock() { lcm_.unsubscribe(sub_); }
  HandlerClock(const HandlerClock&) = delete;
  HandlerClock& operator=(const HandlerClock&) = delete;
  double seconds() const { return seconds_; }

 private:
  void on_message(const lcm::ReceiveBuffer*, const std::string&) {
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - before_.last()).count();
  }
  lcm::LCM& lcm_;
  const HandlerMark& before_;
  lcm::Subscription* sub_ = nullptr;
  double seconds_ = 0.0;
};

}  // namespace hallux::walk
