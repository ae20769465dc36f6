#include "hallux/run_log/run_log.hpp"

#include <lcm/lcm-cpp.hpp>

namespace hallux::run_log {
namespace {

// Appends the message if it is the first one seen for a later tick.
template <class Msg>
void keep_if_new_tick(const lcm::LogEvent& e, std::vector<Msg>& out, long long& undecodable) {
  Msg m;
  if (m.decode(e.data, 0, e.datalen) < 0) {
    ++undecodable;
    return;
  }
  if (!out.empty() && m.tick <= out.back().tick) return;
  out.push_back(std::move(m));
}

}  // namespace

RunLog read_run_log(const std::string& path, unsigned content, const Channels& channels) {
  lcm::LogFile log(path, "r");
  if (!log.good()) throw LogError("cannot read '" + path + "': check the path");
  RunLog run;
  run.path = path;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    ++run.events;
    if ((content & kStates) && e->channel == channels.state) {
      keep_if_new_tick(*e, run.states, run.undecodable);
    } else if ((content & kCommands) && e->channel == channels.command) {
      keep_if_new_tick(*e, run.commands, run.undecodable);
    } else if ((content & kPlans) && e->channel == channels.plan) {
      keep_if_new_tick(*e, run.plans, run.undecodable);
    } else if ((content & kStatuses) && e->channel == channels.status) {
      status_t s;
      if (s.decode(e->data, 0, e->datalen) < 0) ++run.undecodable;
      else run.statuses.push_back(std::move(s));
    }
  }
  return run;
}

}  // namespace hallux::run_log
