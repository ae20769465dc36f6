#pragma once
// Which logged states become the page's frames.  The page keeps exact log
// states (no interpolation): the first state at or after each tick of a
// `rate_hz` grid that starts at the first state, and the last state.

#include <cstddef>
#include <vector>

namespace hallux::view {

// `times` ascending (s).  Returns indices into `times`, ascending, without
// repeats; every state when rate_hz >= the log's own rate.
std::vector<std::size_t> select_frames(const std::vector<double>& times, double rate_hz);

}  // namespace hallux::view
