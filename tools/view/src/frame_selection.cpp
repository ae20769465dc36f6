#include "hallux/view/frame_selection.hpp"

#include <cmath>

namespace hallux::view {

std::vector<std::size_t> select_frames(const std::vector<double>& times, double rate_hz) {
  std::vector<std::size_t> out;
  if (times.empty()) return out;
  const double t0 = times.front();
  // Grid slot of each state (slot k: from tick k to tick k + 1); the first
  // state of a slot is a frame.  The 1e-6 slot slack keeps a state logged
  // on a grid tick (t = k / rate, rounded in binary) in slot k, not k - 1.
  long long last_slot = -1;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const auto slot = static_cast<long long>(std::floor((times[i] - t0) * rate_hz + 1e-6));
    if (slot > last_slot) {
      out.push_back(i);
      last_slot = slot;
    }
  }
  if (out.back() != times.size() - 1) out.push_back(times.size() - 1);
  return out;
}

}  // namespace hallux::view
