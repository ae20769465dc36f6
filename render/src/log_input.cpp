#include <lcm/lcm-cpp.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <ostream>

#include "hallux/render/inputs.hpp"

namespace hallux::render {
namespace {
// Decodes one event into `msg`; counts and reports (once per channel) a
// payload that does not match the type, which means the log was written
// with other message definitions.
template <class Msg>
bool decode(const lcm::LogEvent& ev, Msg& msg, std::map<std::string, long>& bad, std::ostream& log) {
  if (msg.decode(ev.data, 0, ev.datalen) >= 0) return true;
  if (bad[ev.channel]++ == 0)
    log << "hallux-render: channel " << ev.channel << " does not decode as " << Msg::getTypeName()
        << " (log written with other lcmtypes?); its events are skipped\n";
  return false;
}
}  // namespace

void run_log(const std::string& path, const Channels& channels, Session& session, std::ostream& log,
             const volatile std::sig_atomic_t* stop) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe)
      throw RenderError("cannot read log '" + path + "': " + std::strerror(errno) +
                        "; check the --log path");
  }
  lcm::LogFile file(path, "r");
  if (!file.good())
    throw RenderError("cannot open log '" + path + "' as an LCM log; give a file written by lcm-logger");

  std::map<std::string, long> counts, bad;
  long events = 0, decoded_states = 0;
  robot_state_t state;
  walking_plan_t plan;
  footstep_plan_t steps;
  terrain_t ground;
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    if (stop && *stop) {
      log << "hallux-render: interrupted; finishing the outputs\n";
      break;
    }
    ++events;
    ++counts[ev->channel];
    if (ev->channel == channels.state) {
      if (!decode(*ev, state, bad, log)) continue;
      ++decoded_states;
      session.on_state(state);
      if (session.done()) break;
    } else if (ev->channel == channels.plan) {
      if (decode(*ev, plan, bad, log)) session.on_plan(plan);
    } else if (ev->channel == channels.footsteps) {
      if (decode(*ev, steps, bad, log)) session.on_footsteps(steps);
    } else if (ev->channel == channels.terrain) {
      if (decode(*ev, ground, bad, log)) session.on_terrain(ground);
    }
  }
  if (events == 0)
    throw RenderError("log '" + path + "' has no LCM events; is it an LCM log written by lcm-logger?");
  if (decoded_states == 0) {
    std::string seen;
    for (const auto& [name, n] : counts)
      seen += (seen.empty() ? "" : ", ") + name + " x" + std::to_string(n);
    throw RenderError("log '" + path + "' has no robot_state_t messages on channel '" + channels.state +
                      "' (it has: " + seen + "); pass --state-channel NAME, or record the plant's " +
                      "ROBOT_STATE");
  }
}

}  // namespace hallux::render
