#pragma once
// The run identifier every hallux message starts with (see robot_state_t.lcm):
// a plant picks one for its run, the planner, controller and hold answer
// only the run they follow, so two runs on one bus cannot take each other's
// messages.

#include <cstddef>
#include <cstdint>

namespace hallux {

// Reads the run id of any hallux message without decoding it (it is the
// first field after the 8-byte fingerprint); false when the buffer is shorter.
bool peek_run_id(const void* data, size_t size, int64_t& run_id);

// A fresh run id: random, 1 .. 2^53 - 1 (0 means "none").
int64_t new_run_id();

}  // namespace hallux
