#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <exception>
#include <ostream>

#include "hallux/inbox.hpp"
#include "hallux/render/inputs.hpp"
#include "hallux/run_follower.hpp"
#include "hallux/sim_control_t.hpp"

namespace hallux::render {
namespace {
// What the subscriptions feed.  Handlers run inside LCM's C code: a
// malformed message is dropped by the Inbox (hallux/inbox.hpp), and an
// exception from the run is kept here and rethrown by the loop.
struct Handlers {
  RenderRun& render_run;
  bool stop_requested = false;
  std::exception_ptr error;
  std::chrono::steady_clock::time_point last_message = std::chrono::steady_clock::now();

  void touch() { last_message = std::chrono::steady_clock::now(); }
  template <class F>
  void guarded(F f) {
    touch();
    if (error) return;
    try {
      f();
    } catch (...) {
      error = std::current_exception();
    }
  }
};
}  // namespace

std::string run_live(lcm::LCM& bus, const LiveOptions& live, const Channels& channels, RenderRun& render_run,
                     std::ostream& log, const volatile std::sig_atomic_t* stop) {
  Handlers h{render_run, false, nullptr, std::chrono::steady_clock::now()};
  // Unsubscribed on return: `h` lives on this stack frame.  Only the run of
  // the first state heard is drawn (another run on the bus is reported).
  Inbox inbox(bus, [&log](const std::string& text) { log << "hallux-render: " << text << "\n"; });
  RunFollower run;
  run.on_foreign = [&](int64_t other) { log << "hallux-render: " << other_run_text(other, run.run_id()) << "\n"; };
  inbox.subscribe<robot_state_t>(
      channels.state, [&h](const robot_state_t& m) { h.guarded([&] { h.render_run.on_state(m); }); },
      [&run](int64_t id) { return run.accept_state(id); });
  // The plant sends its ground before its first state: it names the run as a state does.
  inbox.subscribe<terrain_t>(
      channels.terrain, [&h](const terrain_t& m) { h.guarded([&] { h.render_run.on_terrain(m); }); },
      [&run](int64_t id) { return run.accept_state(id); });
  inbox.subscribe<walking_plan_t>(
      channels.plan, [&h](const walking_plan_t& m) { h.guarded([&] { h.render_run.on_plan(m); }); },
      [&run](int64_t id) { return run.accept(id); });
  inbox.subscribe<footstep_plan_t>(
      channels.footsteps, [&h](const footstep_plan_t& m) { h.guarded([&] { h.render_run.on_footsteps(m); }); },
      [&run](int64_t id) { return run.accept(id, true); });
  inbox.subscribe<sim_control_t>(
      channels.control,
      [&h](const sim_control_t& m) {
        h.touch();
        if (m.command == sim_control_t::STOP) h.stop_requested = true;
      },
      [&run](int64_t id) { return run.accept(id, true); });
  log << "hallux-render: listening on " << (live.url.empty() ? "the default LCM URL" : live.url) << " for "
      << channels.state << " (Ctrl-C, a STOP on " << channels.control << " or --duration ends it)\n";

  while (true) {
    if (h.error) std::rethrow_exception(h.error);
    if (stop && *stop) return "interrupted by a signal";
    if (h.stop_requested) return "STOP received on " + channels.control;
    if (live.duration && render_run.elapsed() >= *live.duration) return "--duration reached";
    if (render_run.done()) return "--end reached";
    if (live.idle_timeout > 0.0) {
      const double idle = std::chrono::duration<double>(std::chrono::steady_clock::now() - h.last_message).count();
      if (idle > live.idle_timeout) return "no messages for " + std::to_string(live.idle_timeout) + " s";
    }
    // Short waits so signals and the stop conditions are seen promptly.
    if (bus.handleTimeout(100) < 0) {
      // A signal interrupts the wait itself (EINTR): that is a stop, not a failure.
      if (stop && *stop) return "interrupted by a signal";
      return "LCM receive failed";
    }
  }
}

}  // namespace hallux::render
