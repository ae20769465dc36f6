#pragma once
// Reads LCM log files (the format lcm-logger writes) with every length
// checked against the file before it is used.  Written here instead of
// using liblcm's lcm::LogFile: its reader allocates and reads whatever
// length an event header claims, so one corrupt header (a data length of
// 0x7fffffff) made it read into a failed allocation and crash the log
// tools with SIGSEGV.
//
// The format: events one after the other, each a 28-byte big-endian header
// (sync word 0xEDA1DA01, event number int64, timestamp int64 us, channel
// length int32, data length int32), the channel name, the data.  Bytes that
// are not an event, and a header whose lengths do not fit the file, are
// skipped up to the next sync word, as liblcm skips to one; each such
// problem is kept as one line.

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace hallux::lcm_log {

struct LogEvent {
  int64_t eventnum = 0;
  int64_t timestamp = 0;  // us
  std::string channel;
  std::vector<uint8_t> data;
};

// Thrown when the file cannot be opened; the message names the file.
struct LogOpenError : std::runtime_error {
  LogOpenError(const std::string& path, const std::string& why)
      : std::runtime_error("cannot read '" + path + "': " + why + "; check the path"), reason(why) {}
  std::string reason;  // e.g. "No such file or directory"
};

class LogReader {
 public:
  explicit LogReader(const std::string& path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  // The next event; false at the end of the file.
  bool next(LogEvent& event);

  // What did not read cleanly (bytes skipped to resynchronise, an event cut
  // short at the end), one line each, at most a few; empty for a clean log.
  const std::vector<std::string>& problems() const { return problems_; }
  long long skipped_bytes() const { return skipped_; }
  long long events() const { return events_; }
  const std::string& path() const { return path_; }

 private:
  bool find_sync();
  bool read(void* to, long long bytes);
  void problem(const std::string& text);

  std::string path_;
  std::FILE* file_ = nullptr;
  long long size_ = 0, pos_ = 0;
  long long skipped_ = 0, events_ = 0;
  int problem_count_ = 0;
  std::vector<std::string> problems_;
};

}  // namespace hallux::lcm_log
