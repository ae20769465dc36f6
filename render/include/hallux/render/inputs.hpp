#pragma once
// The two ways messages reach a RenderRun: an LCM log file read directly
// (as fast as it renders, no real-time wait), or the live bus (a running
// simulation, or lcm-logplayer replaying a log).

#include <csignal>
#include <iosfwd>
#include <optional>
#include <string>

#include "hallux/render/render_run.hpp"

namespace lcm {
class LCM;
}

namespace hallux::render {

struct Channels {
  std::string state = "ROBOT_STATE";
  std::string plan = "WALKING_PLAN";
  std::string footsteps = "FOOTSTEP_PLAN";
  std::string control = "SIM_CONTROL";
  std::string terrain = "TERRAIN";
};

// Reads `path` in order into `render_run` until its end, render_run.done() or
// *stop.  Throws RenderError for an unreadable file and for a log with no
// decodable robot_state_t on channels.state (naming the channels it has).
void run_log(const std::string& path, const Channels& channels, RenderRun& render_run, std::ostream& log,
             const volatile std::sig_atomic_t* stop = nullptr);

struct LiveOptions {
  std::string url;                 // for open_bus(); empty: LCM's default
  std::optional<double> duration;  // s of simulated time after the first state
  double idle_timeout = 0.0;       // s of wall time without messages; 0 = wait forever
};

// Subscribes on `bus` and feeds `render_run` until a sim_control_t STOP, *stop
// (SIGINT/SIGTERM), --duration, --end or the idle timeout; returns why it
// ended.  The bus is the caller's (a process's UDP bus, or a test's memq).
std::string run_live(lcm::LCM& bus, const LiveOptions& live, const Channels& channels, RenderRun& render_run,
                     std::ostream& log, const volatile std::sig_atomic_t* stop = nullptr);

}  // namespace hallux::render
