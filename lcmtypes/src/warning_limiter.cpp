#include "hallux/warning_limiter.hpp"

#include <cctype>

namespace hallux {

std::string WarningLimiter::kind(const std::string& text) {
  std::string k;
  for (char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c))) k += c;
  return k;
}

std::string WarningLimiter::printable(const std::string& text) {
  std::string out;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      static const char* digits = "0123456789abcdef";
      out += "\\x";
      out += digits[u >> 4];
      out += digits[u & 15];
    }
  }
  return out;
}

std::string WarningLimiter::note(const std::string& key, const std::string& text) {
  ++total_;
  const Clock::time_point now = Clock::now();
  const auto it = keys_.find(key);
  if (it != keys_.end() && std::chrono::duration<double>(now - it->second.last).count() < interval_) {
    ++it->second.held_back;
    return {};
  }
  const long long held_back = it == keys_.end() ? 0 : it->second.held_back;
  keys_[key] = Key{now, 0};
  if (held_back == 0) return printable(text);
  return printable(text) + " (and " + std::to_string(held_back) + " more like it since the last report)";
}

}  // namespace hallux
