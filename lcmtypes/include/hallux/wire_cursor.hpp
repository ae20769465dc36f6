#pragma once
// A bounded walk over one message in LCM's wire format (big-endian scalars,
// strings as an int32 length that counts the closing NUL, variable arrays
// sized by an earlier int32 field), done before lcm-gen's decoder runs:
// that decoder sizes its vectors and strings from the counts in the
// message before it checks them against the buffer, so a negative count
// throws std::length_error inside liblcm's C dispatch (the process aborts)
// and a huge one allocates gigabytes.  The cursor checks every count and
// length against the bytes left first; the first problem is kept, named by
// field, and every later call does nothing.

#include <cstddef>
#include <cstdint>
#include <string>

namespace hallux {

class WireCursor {
 public:
  WireCursor(const void* data, size_t size);

  // The 8-byte type fingerprint that starts every top-level message.
  void fingerprint(int64_t expected, const char* type);
  // `count` fixed-size elements of `width` bytes each (scalars, fixed arrays).
  void fixed(int64_t count, size_t width, const char* field);
  // An int32 array count: >= 0.  Returns 0 once the walk has failed.
  int32_t count(const char* field);
  // `count` strings.
  void strings(int64_t count, const char* field);
  void string(const char* field) { strings(1, field); }

  bool failed() const { return !error_.empty(); }
  // "" when the walk ended exactly at the end of the buffer, else the first problem.
  std::string finish();

 private:
  // `index` >= 0: element `index` of the array `field` (named only in the error).
  bool need(uint64_t bytes, const char* field, int64_t index = -1);
  void fail(const std::string& problem);

  const unsigned char* data_;
  size_t size_, pos_ = 0;
  std::string error_;
};

}  // namespace hallux
