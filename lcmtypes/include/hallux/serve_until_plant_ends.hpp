#pragma once
// The loop of a process that answers the plant (hold, controller, planner):
// handle LCM until the plant announces the end of its run, a signal sets
// `stop`, or the plant, once heard, stays silent for silence_timeout s of
// wall time.  A peer that has heard no plant at all says after
// silence_timeout s what to check, and keeps waiting for one.

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <string>

#include "hallux/run_follower.hpp"

namespace hallux {

enum class PeerEnd { PlantEnded, Stopped, PlantSilent };

struct PeerLoopOptions {
  std::string process;  // for messages, e.g. "hallux-controller"
  std::string lcm_url;  // as given ("" = LCM's default), for the hint
  // Wall s without a ROBOT_STATE of the run before a peer gives up on its
  // plant; longer than the plant's --peer-timeout (5 s), so a stall the
  // plant survives is one its peers survive too.
  double silence_timeout = 10.0;
};

// Prints why it ended when the plant went silent.
PeerEnd serve_until_plant_ends(lcm::LCM& lcm, const RunFollower& run, const std::atomic<bool>& stop,
                               const PeerLoopOptions& options);

// The peer's exit code: 0 the run ended or a signal stopped it, 2 the plant went silent.
inline int exit_code(PeerEnd end) { return end == PeerEnd::PlantSilent ? 2 : 0; }
const char* to_string(PeerEnd end);

}  // namespace hallux
