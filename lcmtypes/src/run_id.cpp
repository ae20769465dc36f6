#include "hallux/run_id.hpp"

#include <random>

namespace hallux {

bool peek_run_id(const void* data, size_t size, int64_t& run_id) {
  if (!data || size < 16) return false;
  const auto* p = static_cast<const unsigned char*>(data) + 8;
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  run_id = static_cast<int64_t>(v);
  return true;
}

int64_t new_run_id() {
  std::random_device device;
  // Below 2^53, so the id survives a trip through a double (command-line checks parse numbers as double).
  std::uniform_int_distribution<int64_t> pick(1, (int64_t{1} << 53) - 1);
  return pick(device);
}

}  // namespace hallux
