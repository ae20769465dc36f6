#pragma once
// Records every channel of an in-process bus into an LCM log file (the
// format of lcm-logger: lcm-logplayer, hallux-render --log and the log tools
// read it).  Event timestamps are simulated time, so the same run gives the
// same file and a replay at speed 1 runs at the simulation's pace.

#include <lcm/lcm-cpp.hpp>

#include <functional>
#include <memory>
#include <string>

namespace hallux::walk {

class BusLogWriter {
 public:
  // `utime` gives the timestamp (us) of a message as it is handled.  Throws
  // std::runtime_error naming the path when it cannot be opened.
  BusLogWriter(lcm::LCM& lcm, const std::string& path, std::function<int64_t()> utime);
  ~BusLogWriter();
  BusLogWriter(const BusLogWriter&) = delete;
  BusLogWriter& operator=(const BusLogWriter&) = delete;

  long long events() const { return events_; }
  double seconds() const { return seconds_; }  // wall time spent writing

 private:
  void on_message(const lcm::ReceiveBuffer* buffer, const std::string& channel);

  lcm::LCM& lcm_;
  std::unique_ptr<lcm::LogFile> file_;
  std::function<int64_t()> utime_;
  lcm::Subscription* sub_ = nullptr;
  long long events_ = 0;
  double seconds_ = 0.0;
};

}  // namespace hallux::walk
