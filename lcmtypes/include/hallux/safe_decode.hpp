#pragma once
// Decoding that a malformed message cannot turn into a crash: the buffer's
// layout is walked with bounds checks first (wire_layout.hpp), and only a
// buffer that is exactly one well-formed message reaches lcm-gen's decoder.

#include <cstddef>
#include <exception>
#include <string>

#include "hallux/wire_layout.hpp"

namespace hallux {

// "" with `out` filled, or what is wrong with the buffer (`out` then unspecified).
template <class Msg>
std::string safe_decode(const void* data, size_t size, Msg& out) {
  WireCursor cursor(data, size);
  cursor.fingerprint(Msg::getHash(), Msg::getTypeName());
  walk_layout(cursor, out);
  const std::string error = cursor.finish();
  if (!error.empty()) return error;
  try {
    if (out.decode(data, 0, static_cast<int>(size)) != static_cast<int>(size))
      return std::string("does not decode as ") + Msg::getTypeName();
  } catch (const std::exception& e) {  // not expected after the walk; never let it reach liblcm
    return std::string("decoding failed: ") + e.what();
  }
  return {};
}

}  // namespace hallux
