#include <map>
#include <memory>
#include <ostream>

#include "hallux/lcm_log/log_reader.hpp"
#include "hallux/render/inputs.hpp"
#include "hallux/safe_decode.hpp"

namespace hallux::render {
namespace {
// Decodes one event into `msg` (bounds-checked, safe_decode.hpp); reports
// the first event per channel that does not decode (a corrupt log, or one
// written with other message definitions) and counts the rest.
template <class Msg>
bool decode(const lcm_log::LogEvent& ev, Msg& msg, std::map<std::string, long>& bad, std::ostream& log) {
  const std::string error = safe_decode(ev.data.data(), ev.data.size(), msg);
  if (error.empty()) return true;
  if (bad[ev.channel]++ == 0)
    log << "hallux-render: " << ev.channel << " event " << ev.eventnum << ": " << Msg::getTypeName() << " " << error
        << "; such events are skipped\n";
  return false;
}
}  // namespace

void run_log(const std::string& path, const Channels& channels, RenderRun& render_run, std::ostream& log,
             const volatile std::sig_atomic_t* stop) {
  std::unique_ptr<lcm_log::LogReader> file;
  try {
    file = std::make_unique<lcm_log::LogReader>(path);
  } catch (const lcm_log::LogOpenError& e) {
    throw RenderError("cannot read log '" + path + "': " + e.reason + "; check the --log path");
  }

  std::map<std::string, long> counts, bad;
  long events = 0, decoded_states = 0;
  robot_state_t state;
  walking_plan_t plan;
  footstep_plan_t steps;
  terrain_t ground;
  lcm_log::LogEvent ev;
  while (file->next(ev)) {
    if (stop && *stop) {
      log << "hallux-render: interrupted; finishing the outputs\n";
      break;
    }
    ++events;
    ++counts[ev.channel];
    if (ev.channel == channels.state) {
      if (!decode(ev, state, bad, log)) continue;
      ++decoded_states;
      render_run.on_state(state);
      if (render_run.done()) break;
    } else if (ev.channel == channels.plan) {
      if (decode(ev, plan, bad, log)) render_run.on_plan(plan);
    } else if (ev.channel == channels.footsteps) {
      if (decode(ev, steps, bad, log)) render_run.on_footsteps(steps);
    } else if (ev.channel == channels.terrain) {
      if (decode(ev, ground, bad, log)) render_run.on_terrain(ground);
    }
  }
  for (const std::string& p : file->problems()) log << "hallux-render: warning: " << p << "\n";
  if (events == 0) throw RenderError("log '" + path + "' has no LCM events; is it an LCM log written by lcm-logger?");
  if (decoded_states == 0) {
    std::string seen;
    for (const auto& [name, n] : counts) seen += (seen.empty() ? "" : ", ") + name + " x" + std::to_string(n);
    throw RenderError("log '" + path + "' has no robot_state_t messages on channel '" + channels.state +
                      "' (it has: " + seen + "); pass --state-channel NAME, or record the plant's " + "ROBOT_STATE");
  }
}

}  // namespace hallux::render
