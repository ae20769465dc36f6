#include "hallux/lcm_log/log_reader.hpp"

#include <cerrno>
#include <cstring>

namespace hallux::lcm_log {
namespace {

constexpr uint32_t kSync = 0xEDA1DA01;
constexpr long long kRestOfHeader = 8 + 8 + 4 + 4;  // after the sync word
// LCM allows channel names up to 63 characters; a longer one is a corrupt header.
constexpr int32_t kMaxChannel = 63;
constexpr int kMaxProblems = 10;

uint64_t big_endian(const unsigned char* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

}  // namespace

LogReader::LogReader(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw LogOpenError(path, std::strerror(errno));
  const bool sized =
      std::fseek(file_, 0, SEEK_END) == 0 && (size_ = std::ftell(file_)) >= 0 && std::fseek(file_, 0, SEEK_SET) == 0;
  if (!sized) {
    std::fclose(file_);
    file_ = nullptr;
    throw LogOpenError(path, "not a regular file");
  }
}

LogReader::~LogReader() {
  if (file_) std::fclose(file_);
}

void LogReader::problem(const std::string& text) {
  ++problem_count_;
  if (problem_count_ <= kMaxProblems)
    problems_.push_back(path_ + ": " + text);
  else if (problem_count_ == kMaxProblems + 1)
    problems_.push_back(path_ + ": more problems not listed");
}

bool LogReader::read(void* to, long long bytes) {
  if (bytes > size_ - pos_) return false;
  if (bytes > 0 && std::fread(to, 1, static_cast<size_t>(bytes), file_) != static_cast<size_t>(bytes)) return false;
  pos_ += bytes;
  return true;
}

// Reads up to and including the next sync word; false at the end of the file.
bool LogReader::find_sync() {
  const long long start = pos_;
  uint32_t window = 0;
  long long seen = 0;
  while (pos_ < size_) {
    const int c = std::fgetc(file_);
    if (c == EOF) break;
    ++pos_;
    window = (window << 8) | static_cast<uint32_t>(c);
    if (++seen >= 4 && window == kSync) {
      const long long skipped = pos_ - 4 - start;
      if (skipped > 0) {
        skipped_ += skipped;
        problem("skipped " + std::to_string(skipped) + " bytes at byte " + std::to_string(start) +
                " that are not an event (a corrupt log)");
      }
      return true;
    }
  }
  if (pos_ > start) {
    skipped_ += pos_ - start;
    problem("skipped the last " + std::to_string(pos_ - start) + " bytes: no event there");
  }
  pos_ = size_;
  return false;
}

bool LogReader::next(LogEvent& event) {
  while (find_sync()) {
    const long long at = pos_ - 4;
    unsigned char h[kRestOfHeader];
    if (!read(h, kRestOfHeader)) {
      problem("the last event, at byte " + std::to_string(at) + ", is cut short in its header (the log was not " +
              "closed cleanly)");
      skipped_ += size_ - at;
      pos_ = size_;
      return false;
    }
    const auto channel_len = static_cast<int32_t>(static_cast<uint32_t>(big_endian(h + 16, 4)));
    const auto data_len = static_cast<int32_t>(static_cast<uint32_t>(big_endian(h + 20, 4)));
    if (channel_len < 1 || channel_len > kMaxChannel || data_len < 0) {
      problem("event at byte " + std::to_string(at) + ": channel length " + std::to_string(channel_len) +
              ", data length " + std::to_string(data_len) + " (a corrupt header); skipped");
      continue;
    }
    const long long left = size_ - pos_;
    if (static_cast<long long>(channel_len) + data_len > left) {
      problem("event at byte " + std::to_string(at) + " claims " + std::to_string(channel_len + 0LL + data_len) +
              " bytes, " + std::to_string(left) + " are left in the file (cut short, or a corrupt header); skipped");
      continue;
    }
    event.eventnum = static_cast<int64_t>(big_endian(h, 8));
    event.timestamp = static_cast<int64_t>(big_endian(h + 8, 8));
    event.channel.resize(static_cast<size_t>(channel_len));
    event.data.resize(static_cast<size_t>(data_len));
    if (!read(&event.channel[0], channel_len) || !read(event.data.data(), data_len)) {
      problem("read error at byte " + std::to_string(at));
      pos_ = size_;
      return false;
    }
    ++events_;
    return true;
  }
  return false;
}

}  // namespace hallux::lcm_log
