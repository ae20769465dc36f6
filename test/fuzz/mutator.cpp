#include "mutator.hpp"

#include <cmath>
#include <cstring>
#include <limits>

namespace hallux::test {
namespace {

void put_be32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<uint8_t>(v >> (24 - 8 * i));
}

uint32_t be32(const std::vector<uint8_t>& b, size_t at) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | b[at + i];
  return v;
}

}  // namespace

std::vector<uint8_t> Mutator::mutate(const std::vector<uint8_t>& valid, size_t keep) {
  std::vector<uint8_t> b = valid;
  if (chance(0.05)) keep = 0;
  const int n = 1 + static_cast<int>(below(4));
  for (int i = 0; i < n; ++i) one(b, keep);
  return b;
}

void Mutator::one(std::vector<uint8_t>& b, size_t keep) {
  static const uint32_t ints[] = {0xffffffffu, 0u, 1u, 0x7fffffffu, 0x80000000u, 0xffffu, 0x10000u, 0xfffffffeu};
  static const double doubles[] = {std::nan(""),
                                   std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity(),
                                   1e300,
                                   -1e300,
                                   0.0,
                                   5e-324,
                                   1e9};
  const size_t free_from = std::min(keep, b.size());
  const size_t span = b.size() - free_from;
  switch (below(9)) {
    case 0:  // flip a bit
      if (span > 0) b[free_from + below(span)] ^= static_cast<uint8_t>(1u << below(8));
      break;
    case 1:  // a random byte
      if (span > 0) b[free_from + below(span)] = static_cast<uint8_t>(below(256));
      break;
    case 2: {                     // an interesting int32 over a small one (a count or a string length)
      std::vector<size_t> small;  // in a window of 512 bytes: logs are large
      const size_t from = free_from + (span > 512 ? below(span - 512) : 0);
      for (size_t at = from; at + 4 <= b.size() && at < from + 512; ++at)
        if (be32(b, at) <= 4096 && be32(b, at) > 0) small.push_back(at);
      if (!small.empty()) put_be32(b, small[below(small.size())], ints[below(std::size(ints))]);
      break;
    }
    case 3:  // an interesting int32 anywhere
      if (span >= 4) put_be32(b, free_from + below(span - 3), ints[below(std::size(ints))]);
      break;
    case 4:  // an interesting double (big-endian) anywhere
      if (span >= 8) {
        uint64_t u = 0;
        const double d = doubles[below(std::size(doubles))];
        std::memcpy(&u, &d, 8);
        const size_t at = free_from + below(span - 7);
        for (int i = 0; i < 8; ++i) b[at + i] = static_cast<uint8_t>(u >> (56 - 8 * i));
      }
      break;
    case 5:  // cut
      b.resize(free_from + below(span + 1));
      break;
    case 6: {  // insert random bytes
      const size_t at = free_from + below(span + 1), count = 1 + below(16);
      std::vector<uint8_t> junk(count);
      for (uint8_t& x : junk) x = static_cast<uint8_t>(below(256));
      b.insert(b.begin() + static_cast<long>(at), junk.begin(), junk.end());
      break;
    }
    case 7:  // delete a range
      if (span > 0) {
        const size_t at = free_from + below(span), count = 1 + below(std::min<size_t>(span - (at - free_from), 64));
        b.erase(b.begin() + static_cast<long>(at), b.begin() + static_cast<long>(at + count));
      }
      break;
    case 8:  // repeat a chunk
      if (span > 0) {
        const size_t at = free_from + below(span), count = 1 + below(std::min<size_t>(b.size() - at, 64));
        const std::vector<uint8_t> chunk(b.begin() + static_cast<long>(at), b.begin() + static_cast<long>(at + count));
        b.insert(b.begin() + static_cast<long>(at), chunk.begin(), chunk.end());
      }
      break;
  }
}

}  // namespace hallux::test
