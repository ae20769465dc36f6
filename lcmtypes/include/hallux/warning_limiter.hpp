#pragma once
// How often a repeated problem is reported: the first time for each key
// (e.g. a channel) at once, then at most once per interval, the next report
// counting the ones held back.  A stream of bad messages then costs one
// STATUS line a second, not one per message.

#include <chrono>
#include <map>
#include <string>

namespace hallux {

class WarningLimiter {
 public:
  explicit WarningLimiter(double interval_s = 1.0) : interval_(interval_s) {}

  // Counts one occurrence; returns the text to report now, or "" to hold it back.
  std::string note(const std::string& key, const std::string& text);
  // The same, keyed by the kind of problem: `text` with its numbers left out
  // (so "tick 5: NaN" and "tick 6: NaN" are one kind, a missing joint another).
  std::string note_kind(const std::string& code, const std::string& text) {
    return note(code + ":" + kind(text), text);
  }
  static std::string kind(const std::string& text);
  // `text` with bytes that are not printable ASCII written as \xNN: a report
  // quotes names out of malformed messages, and those reach terminals.
  static std::string printable(const std::string& text);
  long long total() const { return total_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Key {
    Clock::time_point last;
    long long held_back = 0;
  };
  double interval_;
  std::map<std::string, Key> keys_;
  long long total_ = 0;
};

}  // namespace hallux
