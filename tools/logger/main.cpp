// hallux-logger: lcm-logger's job (every channel into an LCM log file, in
// lcm-logger's format) without its silent losses: LCM drops a message for a
// subscription that already has 30 waiting (LCM's default queue capacity),
// which lcm-logger keeps, so a logger descheduled for ~10 ms on a busy machine
// loses states at 1 kHz (seen: 111 of 2000).  Here the queue is unbounded.
#include <CLI/CLI.hpp>

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "hallux/cli/number_checks.hpp"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

class Writer {
 public:
  explicit Writer(lcm::LogFile& file) : file_(file) {}
  void on_message(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    lcm::LogEvent event;
    event.eventnum = count_;
    event.timestamp = buffer->recv_utime;  // wall clock at receipt, as lcm-logger stamps it
    event.channel = channel;
    event.datalen = static_cast<int32_t>(buffer->data_size);
    event.data = buffer->data;
    if (file_.writeEvent(&event) != 0) failed_ = true;
    ++count_;
  }
  long long count() const { return count_; }
  bool failed() const { return failed_; }

 private:
  lcm::LogFile& file_;
  long long count_ = 0;
  bool failed_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hallux-logger: record an LCM bus into a log file (lcm-logger's format: lcm-logplayer,\n"
      "hallux-render --log and the log tools read it), keeping every message however long the\n"
      "logger is kept off the CPU. Stops on SIGINT/SIGTERM."};
  std::string path, lcm_url, channel = ".*";
  bool force = false, quiet = false;
  app.add_option("file", path, "log file to write")->required();
  app.add_option("--lcm-url,-l", lcm_url, "LCM provider URL (default: $LCM_DEFAULT_URL or LCM's default)");
  app.add_option("--channel,-c", channel, "channel regular expression")->capture_default_str();
  app.add_flag("--force,-f", force, "overwrite an existing file");
  app.add_flag("--quiet,-q", quiet, "no summary line at the end");
  HALLUX_CLI_PARSE(app, argc, argv);
  if (!force && std::filesystem::exists(path)) {
    std::fprintf(stderr, "hallux-logger: '%s' exists: pass --force to overwrite it\n", path.c_str());
    return 1;
  }
  lcm::LogFile file(path, "w");
  if (!file.good()) {
    std::fprintf(stderr, "hallux-logger: cannot write '%s': check the directory\n", path.c_str());
    return 1;
  }
  lcm::LCM lcm(lcm_url);
  if (!lcm.good()) {
    std::fprintf(stderr, "hallux-logger: cannot open LCM at '%s'\n", lcm_url.c_str());
    return 1;
  }
  Writer writer(file);
  lcm::Subscription* sub = lcm.subscribe(channel, &Writer::on_message, &writer);
  sub->setQueueCapacity(0);  // unbounded: never drop
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  while (!g_stop && !writer.failed()) lcm.handleTimeout(100);
  // What was sent before the signal may still be queued, or still in the
  // socket for LCM's receive thread to read (tools/hallux runs the logger at
  // a lower priority, so it can trail the run on a busy machine): write until
  // the bus has been quiet for 100 ms, for at most 5 s (a shared bus that
  // never goes quiet must not keep the logger from stopping).
  constexpr int kQuietMs = 100;
  const auto drain_end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!writer.failed() && std::chrono::steady_clock::now() < drain_end && lcm.handleTimeout(kQuietMs) > 0) {
  }
  if (writer.failed()) {
    std::fprintf(stderr, "hallux-logger: writing '%s' failed (disk full?) after %lld messages\n", path.c_str(),
                 writer.count());
    return 1;
  }
  if (!quiet) std::fprintf(stderr, "hallux-logger: %lld messages in %s\n", writer.count(), path.c_str());
  return 0;
}
