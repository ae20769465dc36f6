#include "hallux/view/binary_blob.hpp"

#include <glib.h>

#include <cstdint>
#include <memory>

namespace hallux::view {

// The page reads the bytes as the browser's typed arrays, which are
// little-endian on every machine a browser runs on; so must we be.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "hallux-view writes little-endian arrays");

std::string base64(const void* data, std::size_t bytes) {
  if (bytes == 0) return "";
  const std::unique_ptr<gchar, decltype(&g_free)> s(g_base64_encode(static_cast<const guchar*>(data), bytes), &g_free);
  return s.get();
}

template <>
const char* blob_type<float>() {
  return "f4";
}
template <>
const char* blob_type<double>() {
  return "f8";
}
template <>
const char* blob_type<std::int8_t>() {
  return "i1";
}
template <>
const char* blob_type<std::int32_t>() {
  return "i4";
}
template <>
const char* blob_type<std::uint32_t>() {
  return "u4";
}

}  // namespace hallux::view
