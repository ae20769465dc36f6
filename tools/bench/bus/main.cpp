// hallux-bench-bus: what one lockstep exchange costs on the LCM bus alone.
// A lockstep tick of the three-process walk holds at least one round trip
// (ROBOT_STATE out to the controller, JOINT_COMMAND back), so 1 / round trip
// bounds the ticks per second before any simulation or control is computed.
// This program measures that round trip between two processes with messages
// of the walk's sizes, with and without passive subscribers of every channel
// (the planner's and the logger's share of the fan-out), in a private network
// namespace. Prints figures; asserts nothing.
#include <CLI/CLI.hpp>

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "hallux/cli/number_checks.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPeerTimeout = 5.0;  // s a helper waits for the bench before it gives up

// The bench's channels, named after its pid so that two benches (or a bench
// and a walk, with --host-bus) on one bus do not answer each other.
struct Channels {
  std::string ping, pong, ready, stop;
  explicit Channels(const std::string& tag)
      : ping("BENCH_PING_" + tag), pong("BENCH_PONG_" + tag), ready("BENCH_READY_" + tag), stop("BENCH_STOP_" + tag) {}
};

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Options {
  std::string url = "udpm://239.255.76.67:7667?ttl=0";
  int rounds = 3000;
  int listeners = 2;
  int size_out = 1528;   // ROBOT_STATE of the toe model, bytes
  int size_back = 1559;  // JOINT_COMMAND
  bool host_bus = false;
  std::string role;  // internal: echo or listen
  std::string tag;   // internal: the bench's pid, in its channel names
};

// A helper process: `echo` answers every ping with a pong of `size_back`
// bytes carrying the ping's sequence number; `listen` subscribes to every
// channel, as lcm-logger does, and drops what it gets. Both announce
// themselves on the ready channel and end on the stop channel, when the
// bench has been silent for kPeerTimeout, or when the bench dies.
int run_helper(const Options& o) {
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() == 1) return 0;  // the bench died before the line above
  const Channels ch(o.tag);
  lcm::LCM lcm(o.url);
  if (!lcm.good()) {
    std::fprintf(stderr, "hallux-bench-bus %s: cannot open LCM at '%s'\n", o.role.c_str(), o.url.c_str());
    return 1;
  }
  bool stop = false, pinged = false;
  std::vector<uint8_t> pong(static_cast<size_t>(o.size_back), 0);
  auto last = Clock::now();
  auto on_any = [&](const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    // Only the bench's own messages show it is alive (a listener also hears its own).
    if (channel == ch.stop) stop = true;
    if (channel != ch.ping) return;
    last = Clock::now();
    pinged = true;
    if (o.role == "echo" && buffer->data_size >= sizeof(uint64_t)) {
      std::memcpy(pong.data(), buffer->data, sizeof(uint64_t));
      lcm.publish(ch.pong, pong.data(), static_cast<unsigned>(pong.size()));
    }
  };
  struct Handler {
    decltype(on_any)* f;
    void on(const lcm::ReceiveBuffer* b, const std::string& c) { (*f)(b, c); }
  } handler{&on_any};
  if (o.role == "echo") {
    lcm.subscribe(ch.ping, &Handler::on, &handler);
    lcm.subscribe(ch.stop, &Handler::on, &handler);
  } else {
    lcm.subscribe(".*", &Handler::on, &handler);
  }
  // Announce until the bench, having heard every helper, starts pinging.
  const int32_t pid = ::getpid();
  while (!stop && !pinged && seconds_since(last) < kPeerTimeout) {
    lcm.publish(ch.ready, &pid, sizeof(pid));
    lcm.handleTimeout(50);
  }
  while (!stop && seconds_since(last) < kPeerTimeout) lcm.handleTimeout(100);
  return 0;
}

struct Figures {
  double median = 0, p10 = 0, p90 = 0, publish_median = 0;
  int lost = 0;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

// -1 (with a message) when the helper cannot be started.
pid_t spawn_helper(const std::string& self, const Options& o, const char* role) {
  const std::string back = std::to_string(o.size_back);
  std::vector<std::string> args = {self, "--role", role, "--tag", o.tag, "--lcm-url", o.url, "--size-back", back};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) std::fprintf(stderr, "hallux-bench-bus: cannot start a helper: %s\n", std::strerror(errno));
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    std::perror("hallux-bench-bus: exec helper");
    ::_exit(127);
  }
  return pid;
}

// Waits for the helpers to end after the stop message; kills those still up
// after kPeerTimeout (one that missed the stop).
void reap_helpers(const std::vector<pid_t>& helpers) {
  const auto since = Clock::now();
  for (pid_t pid : helpers) {
    if (pid <= 0) continue;
    int status = 0;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
      if (seconds_since(since) > kPeerTimeout) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        break;
      }
      ::usleep(10000);
    }
  }
}

// Starts the echo and `listeners` passive subscribers, times `rounds` round
// trips after a warm-up, then stops the helpers.
bool measure(const std::string& self, const Options& o, int listeners, Figures& out) {
  lcm::LCM lcm(o.url);
  if (!lcm.good()) {
    std::fprintf(stderr, "hallux-bench-bus: cannot open LCM at '%s': check --lcm-url\n", o.url.c_str());
    return false;
  }
  bool ok = true;
  std::set<int32_t> ready;  // helpers' pids: each announces itself until the first ping
  uint64_t expected = 0;
  bool answered = false;
  struct Handler {
    std::set<int32_t>* ready;
    uint64_t* expected;
    bool* answered;
    void on_ready(const lcm::ReceiveBuffer* b, const std::string&) {
      int32_t pid = 0;
      if (b->data_size >= sizeof(pid)) std::memcpy(&pid, b->data, sizeof(pid));
      ready->insert(pid);
    }
    void on_pong(const lcm::ReceiveBuffer* b, const std::string&) {
      uint64_t seq = 0;
      if (b->data_size >= sizeof(seq)) std::memcpy(&seq, b->data, sizeof(seq));
      if (seq == *expected) *answered = true;
    }
  } handler{&ready, &expected, &answered};
  const Channels ch(o.tag);
  lcm.subscribe(ch.ready, &Handler::on_ready, &handler);
  lcm.subscribe(ch.pong, &Handler::on_pong, &handler);
  std::vector<pid_t> helpers = {spawn_helper(self, o, "echo")};
  for (int i = 0; i < listeners; ++i) helpers.push_back(spawn_helper(self, o, "listen"));
  if (std::find(helpers.begin(), helpers.end(), -1) != helpers.end()) ok = false;
  std::vector<uint8_t> ping(static_cast<size_t>(o.size_out), 0);
  const auto started = Clock::now();
  while (ok && static_cast<int>(ready.size()) < 1 + listeners) {  // every helper has subscribed and is heard
    lcm.handleTimeout(50);
    if (seconds_since(started) > kPeerTimeout) {
      std::fprintf(stderr,
                   "hallux-bench-bus: only %d of %d helpers answered in %.0f s on '%s' (is multicast on? "
                   "tools/hallux-netns sets it up; README: Multicast troubleshooting)\n",
                   static_cast<int>(ready.size()), 1 + listeners, kPeerTimeout, o.url.c_str());
      ok = false;
    }
  }
  std::vector<double> rtt, publish;
  const int warmup = std::max(50, o.rounds / 20);
  for (int i = 0; ok && i < warmup + o.rounds; ++i) {
    expected = static_cast<uint64_t>(i) + 1;
    answered = false;
    std::memcpy(ping.data(), &expected, sizeof(expected));
    const auto t0 = Clock::now();
    lcm.publish(ch.ping, ping.data(), static_cast<unsigned>(ping.size()));
    const auto t1 = Clock::now();
    while (!answered && seconds_since(t0) < 1.0) lcm.handleTimeout(1000);
    if (!answered) {
      ++out.lost;
      if (out.lost > 10) {
        std::fprintf(stderr, "hallux-bench-bus: more than 10 pings unanswered within 1 s: stopping\n");
        ok = false;
      }
      continue;
    }
    if (i < warmup) continue;
    rtt.push_back(seconds_since(t0) * 1e6);
    publish.push_back(std::chrono::duration<double>(t1 - t0).count() * 1e6);
  }
  const uint8_t one = 1;
  lcm.publish(ch.stop, &one, 1);
  reap_helpers(helpers);
  out.median = percentile(rtt, 0.5);
  out.p10 = percentile(rtt, 0.1);
  out.p90 = percentile(rtt, 0.9);
  out.publish_median = percentile(publish, 0.5);
  return ok && !rtt.empty();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hallux-bench-bus: the round trip of one lockstep exchange on the LCM bus, between two\n"
      "processes, with messages of the walk's sizes (ROBOT_STATE out, JOINT_COMMAND back), alone\n"
      "and with passive subscribers of every channel (like the planner and the logger). A lockstep\n"
      "tick holds at least one round trip, so 1 / round trip bounds the three-process walk's\n"
      "ticks per second before any computation. Runs in a private network namespace\n"
      "(tools/hallux-netns) unless --host-bus. Prints figures, asserts nothing."};
  Options o;
  app.add_option("--rounds", o.rounds, "timed round trips per configuration")
      ->capture_default_str()
      ->check(CLI::Range(10, 10000000));
  app.add_option("--listeners", o.listeners, "passive subscribers in the second configuration")
      ->capture_default_str()
      ->check(CLI::Range(0, 16));
  app.add_option("--size-out", o.size_out, "bytes of each ping (the toe model's ROBOT_STATE)")
      ->capture_default_str()
      ->check(CLI::Range(8, 60000));
  app.add_option("--size-back", o.size_back, "bytes of each answer (its JOINT_COMMAND)")
      ->capture_default_str()
      ->check(CLI::Range(8, 60000));
  app.add_option("--lcm-url", o.url, "LCM URL")->capture_default_str();
  app.add_flag("--host-bus", o.host_bus, "use the host's network (no private namespace)");
  app.add_option("--role", o.role, "internal: run as a helper (echo or listen)")
      ->check(CLI::IsMember({"echo", "listen"}))
      ->group("");
  app.add_option("--tag", o.tag, "internal: the bench's channel tag")->group("");
  HALLUX_CLI_PARSE(app, argc, argv);
  if (!o.role.empty()) return run_helper(o);

  if (!o.host_bus && std::getenv("HALLUX_IN_NETNS") == nullptr) {
    std::vector<std::string> args = {std::string(HALLUX_SOURCE_DIR) + "/tools/hallux-netns"};
    for (int i = 0; i < argc; ++i) args.emplace_back(argv[i]);
    std::vector<char*> exec_argv;
    for (std::string& a : args) exec_argv.push_back(a.data());
    exec_argv.push_back(nullptr);
    ::execv(exec_argv[0], exec_argv.data());
    std::fprintf(stderr, "hallux-bench-bus: cannot run %s: %s (pass --host-bus to use the host's network)\n",
                 exec_argv[0], std::strerror(errno));
    return 1;
  }
  o.tag = std::to_string(::getpid());
  char self[4096] = {0};
  if (::readlink("/proc/self/exe", self, sizeof(self) - 1) <= 0) {
    std::fprintf(stderr, "hallux-bench-bus: cannot find its own executable (/proc/self/exe)\n");
    return 1;
  }
  std::printf("hallux-bench-bus: %s%s, %d timed round trips, %d B out, %d B back\n", o.url.c_str(),
              o.host_bus ? " (host network)" : " (private network namespace)", o.rounds, o.size_out, o.size_back);
  std::vector<int> configurations = {0};
  if (o.listeners > 0) configurations.push_back(o.listeners);
  for (int listeners : configurations) {
    Figures f;
    if (!measure(self, o, listeners, f)) return 1;
    std::printf(
        "  2 processes + %d listeners: round trip median %.0f us [p10 %.0f, p90 %.0f], publish call %.0f us"
        "%s; the bus alone bounds a lockstep 1 kHz walk at %.0f ticks/s, %.1fx real time\n",
        listeners, f.median, f.p10, f.p90, f.publish_median,
        f.lost > 0 ? (", " + std::to_string(f.lost) + " pings lost").c_str() : "", 1e6 / f.median, 1e3 / f.median);
  }
  return 0;
}
