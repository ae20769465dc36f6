#include "hallux/wire_cursor.hpp"

#include <climits>
#include <cstdio>

namespace hallux {
namespace {

uint64_t big_endian(const unsigned char* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

std::string hex(int64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string element_name(const char* field, int64_t index) {
  return index < 0 ? std::string(field) : std::string(field) + "[" + std::to_string(index) + "]";
}

}  // namespace

WireCursor::WireCursor(const void* data, size_t size) : data_(static_cast<const unsigned char*>(data)), size_(size) {
  if (size > static_cast<size_t>(INT_MAX)) fail(std::to_string(size) + " bytes, more than LCM's decoders take (2 GiB)");
  if (!data && size > 0) fail("no data");
}

void WireCursor::fail(const std::string& problem) {
  if (error_.empty()) error_ = problem;
}

bool WireCursor::need(uint64_t bytes, const char* field, int64_t index) {
  if (failed()) return false;
  if (bytes > size_ - pos_) {
    fail("the message ends inside " + element_name(field, index) + " (" + std::to_string(bytes) +
         " bytes needed at byte " + std::to_string(pos_) + ", " + std::to_string(size_ - pos_) + " left)");
    return false;
  }
  return true;
}

void WireCursor::fingerprint(int64_t expected, const char* type) {
  if (!need(8, "the type fingerprint")) return;
  const auto found = static_cast<int64_t>(big_endian(data_ + pos_, 8));
  if (found != expected) {
    fail("fingerprint " + hex(found) + ", expected " + hex(expected) + " (written with other message " +
         "definitions, or another type than " + type + ")");
    return;
  }
  pos_ += 8;
}

void WireCursor::fixed(int64_t count, size_t width, const char* field) {
  if (failed()) return;
  if (count < 0) {
    fail(std::string(field) + ": " + std::to_string(count) + " elements");
    return;
  }
  // count < 2^31 and width <= 8 here, so the product cannot overflow.
  const uint64_t bytes = static_cast<uint64_t>(count) * width;
  if (need(bytes, field)) pos_ += bytes;
}

int32_t WireCursor::count(const char* field) {
  if (!need(4, field)) return 0;
  const auto n = static_cast<int32_t>(static_cast<uint32_t>(big_endian(data_ + pos_, 4)));
  if (n < 0) {
    fail(std::string(field) + " = " + std::to_string(n) + ": an array count must be >= 0");
    return 0;
  }
  pos_ += 4;
  return n;
}

void WireCursor::strings(int64_t count, const char* field) {
  if (failed()) return;
  // Each string takes at least 5 bytes (its length and its NUL): check the
  // whole array against what is left before walking it.
  if (count < 0 || !need(static_cast<uint64_t>(count) * 5, field)) {
    if (count < 0) fail(std::string(field) + ": " + std::to_string(count) + " strings");
    return;
  }
  for (int64_t i = 0; i < count; ++i) {
    const int64_t index = count == 1 ? -1 : i;  // a lone string is named by its field
    if (!need(4, field, index)) return;
    const auto length = static_cast<int32_t>(static_cast<uint32_t>(big_endian(data_ + pos_, 4)));
    pos_ += 4;
    if (length < 1) {
      fail(element_name(field, index) + ": string length " + std::to_string(length) +
           " (at least 1: the length counts the closing NUL)");
      return;
    }
    if (!need(static_cast<uint64_t>(length), field, index)) return;
    if (data_[pos_ + length - 1] != 0) {
      fail(element_name(field, index) + ": the string does not end in a NUL");
      return;
    }
    pos_ += length;
  }
}

std::string WireCursor::finish() {
  if (!failed() && pos_ != size_)
    fail(std::to_string(size_ - pos_) + " bytes after the end of the message (" + std::to_string(pos_) +
         " expected): sent with other message definitions?");
  return error_;
}

}  // namespace hallux
