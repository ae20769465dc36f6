#pragma once
// The loop of a process that answers the plant (hold, controller, planner):
// handle LCM until the plant announces the end of its run, a signal sets
// `stop`, or no reply has been sent for `idle_timeout` s after the first one.

#include <lcm/lcm-cpp.hpp>

#include <atomic>

namespace hallux {

// `node` has plant_ended(); `replies()` counts the messages it has sent.
template <class Node, class Replies>
void serve_until_plant_ends(lcm::LCM& lcm, const Node& node, Replies replies,
                            const std::atomic<bool>& stop, double idle_timeout) {
  constexpr int kWaitMs = 100;
  double idle = 0.0;
  while (!stop && !node.plant_ended()) {
    const long long before = replies();
    lcm.handleTimeout(kWaitMs);
    idle = replies() == before ? idle + kWaitMs * 1e-3 : 0.0;
    if (replies() > 0 && idle > idle_timeout) break;  // the plant has gone
  }
}

}  // namespace hallux
