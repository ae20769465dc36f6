#pragma once
// Numeric arrays travel in the page as base64 of their little-endian bytes
// (the page decodes them straight into typed arrays): a quarter of the size
// of decimal text and no parsing of numbers.

#include <cstddef>
#include <string>
#include <vector>

namespace hallux::view {

// Base64 (RFC 4648, with padding) of `bytes` bytes at `data` (GLib's encoder).
std::string base64(const void* data, std::size_t bytes);

template <class T>
std::string base64(const std::vector<T>& v) {
  return base64(v.data(), v.size() * sizeof(T));
}

// The page's name for an element type: "f4", "f8", "i1", "i4", "u4".
template <class T>
const char* blob_type();

}  // namespace hallux::view
