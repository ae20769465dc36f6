#include "hallux/serve_until_plant_ends.hpp"

#include <cstdio>

namespace hallux {

const char* to_string(PeerEnd end) {
  switch (end) {
    case PeerEnd::PlantEnded: return "the plant ended its run";
    case PeerEnd::Stopped: return "stopped by a signal";
    case PeerEnd::PlantSilent: return "the plant went silent";
  }
  return "?";
}

PeerEnd serve_until_plant_ends(lcm::LCM& lcm, const RunFollower& run, const std::atomic<bool>& stop,
                               const PeerLoopOptions& o) {
  constexpr int kWaitMs = 100;
  const char* name = o.process.c_str();
  bool hinted = false;
  while (true) {
    if (stop) return PeerEnd::Stopped;
    if (run.plant_ended()) return PeerEnd::PlantEnded;
    const double silent = run.silent_for();
    if (run.heard_plant() && silent > o.silence_timeout) {
      std::fprintf(stderr,
                   "%s: no ROBOT_STATE from the plant (run %lld) for %.1f s after tick %lld, and no end of its "
                   "run: it was killed, or the bus to it went away; stopping\n",
                   name, static_cast<long long>(run.run_id()), silent, static_cast<long long>(run.last_tick()));
      return PeerEnd::PlantSilent;
    }
    if (!run.heard_plant() && !hinted && silent > o.silence_timeout) {
      std::fprintf(stderr,
                   "%s: no ROBOT_STATE heard in %.1f s on %s: is hallux-plant running on the same --lcm-url? "
                   "A plant on another host needs ttl=1 in the URL (e.g. udpm://239.255.76.67:7667?ttl=1) and a "
                   "multicast route on both hosts (ip route get 239.255.76.67; README, 'Multicast "
                   "troubleshooting'). Still waiting\n",
                   name, o.silence_timeout, o.lcm_url.empty() ? "LCM's default URL" : o.lcm_url.c_str());
      hinted = true;
    }
    lcm.handleTimeout(kWaitMs);  // < 0 when a signal interrupts the wait: `stop` says so
  }
}

}  // namespace hallux
