#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <exception>
#include <ostream>

#include "hallux/render/inputs.hpp"
#include "hallux/sim_control_t.hpp"

namespace hallux::render {
namespace {
// lcm-cpp 1.3 takes member-function handlers, not lambdas.  Handlers run
// inside LCM's C code, so an exception must not cross it: it is kept and
// rethrown by the loop.
struct Handlers {
  Session& session;
  bool stop_requested = false;
  std::exception_ptr error;
  std::chrono::steady_clock::time_point last_message = std::chrono::steady_clock::now();

  void touch() { last_message = std::chrono::steady_clock::now(); }
  void state(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* m) {
    touch();
    if (error) return;
    try {
      session.on_state(*m);
    } catch (...) {
      error = std::current_exception();
    }
  }
  void plan(const lcm::ReceiveBuffer*, const std::string&, const walking_plan_t* m) {
    touch();
    session.on_plan(*m);
  }
  void steps(const lcm::ReceiveBuffer*, const std::string&, const footstep_plan_t* m) {
    touch();
    session.on_footsteps(*m);
  }
  void terrain(const lcm::ReceiveBuffer*, const std::string&, const terrain_t* m) {
    touch();
    session.on_terrain(*m);
  }
  void control(const lcm::ReceiveBuffer*, const std::string&, const sim_control_t* m) {
    touch();
    if (m->command == sim_control_t::STOP) stop_requested = true;
  }
};
}  // namespace

std::string run_live(lcm::LCM& bus, const LiveOptions& live, const Channels& channels,
                     Session& session, std::ostream& log, const volatile std::sig_atomic_t* stop) {
  Handlers h{session, false, nullptr, std::chrono::steady_clock::now()};
  // Unsubscribed on return: `h` lives on this stack frame.
  lcm::Subscription* subs[] = {bus.subscribe(channels.state, &Handlers::state, &h),
                               bus.subscribe(channels.plan, &Handlers::plan, &h),
                               bus.subscribe(channels.footsteps, &Handlers::steps, &h),
                               bus.subscribe(channels.control, &Handlers::control, &h),
                               bus.subscribe(channels.terrain, &Handlers::terrain, &h)};
  struct Unsubscribe {
    lcm::LCM& bus;
    lcm::Subscription** subs;
    ~Unsubscribe() {
      for (lcm::Subscription* s : {subs[0], subs[1], subs[2], subs[3], subs[4]}) bus.unsubscribe(s);
    }
  } unsubscribe{bus, subs};
  log << "hallux-render: listening on " << (live.url.empty() ? "the default LCM URL" : live.url)
      << " for " << channels.state << " (Ctrl-C, a STOP on " << channels.control << " or --duration ends it)\n";

  while (true) {
    if (h.error) std::rethrow_exception(h.error);
    if (stop && *stop) return "interrupted by a signal";
    if (h.stop_requested) return "STOP received on " + channels.control;
    if (live.duration && session.elapsed() >= *live.duration) return "--duration reached";
    if (session.done()) return "--end reached";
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
