#include "hallux/run_log/run_log.hpp"

#include <map>
#include <memory>

#include "hallux/lcm_log/log_reader.hpp"
#include "hallux/safe_decode.hpp"

namespace hallux::run_log {
namespace {

class Reading {
 public:
  explicit Reading(RunLog& run) : run_(run) {}

  // Decodes `e` as Msg; false (counted, the first problem per channel kept) when it does not decode.
  template <class Msg>
  bool decode(const lcm_log::LogEvent& e, Msg& m) {
    const std::string error = safe_decode(e.data.data(), e.data.size(), m);
    if (error.empty()) return true;
    ++run_.undecodable;
    if (bad_[e.channel]++ == 0)
      run_.problems.push_back(run_.path + ": " + e.channel + " event " + std::to_string(e.eventnum) + ": " +
                              Msg::getTypeName() + " " + error + " (such events are skipped)");
    return false;
  }
  // True for a message of the log's run (the first ROBOT_STATE's); run 0 is
  // a process that had not heard the plant yet.
  bool of_the_run(int64_t run_id, bool state) {
    if (state && run_.run_id == 0) run_.run_id = run_id;
    if (run_id == run_.run_id || run_id == 0) return true;
    ++run_.other_runs;
    return false;
  }
  // Appends the message if it is of the run and the first one seen for a later tick.
  template <class Msg>
  void keep_if_new_tick(const lcm_log::LogEvent& e, std::vector<Msg>& out, bool state = false) {
    Msg m;
    if (!decode(e, m) || !of_the_run(m.run_id, state)) return;
    if (!out.empty() && m.tick <= out.back().tick) return;
    out.push_back(std::move(m));
  }

 private:
  RunLog& run_;
  std::map<std::string, long long> bad_;
};

}  // namespace

RunLog read_run_log(const std::string& path, unsigned content, const Channels& channels) {
  RunLog run;
  run.path = path;
  std::unique_ptr<lcm_log::LogReader> log;
  try {
    log = std::make_unique<lcm_log::LogReader>(path);
  } catch (const lcm_log::LogOpenError& e) {
    throw LogError(e.what());
  }
  Reading reading(run);
  lcm_log::LogEvent e;
  while (log->next(e)) {
    ++run.events;
    if ((content & kStates) && e.channel == channels.state) {
      reading.keep_if_new_tick(e, run.states, true);
    } else if ((content & kCommands) && e.channel == channels.command) {
      reading.keep_if_new_tick(e, run.commands);
    } else if ((content & kPlans) && e.channel == channels.plan) {
      reading.keep_if_new_tick(e, run.plans);
    } else if ((content & kStatuses) && e.channel == channels.status) {
      status_t s;
      if (reading.decode(e, s) && reading.of_the_run(s.run_id, false)) run.statuses.push_back(std::move(s));
    }
  }
  std::vector<std::string> problems = log->problems();
  problems.insert(problems.end(), run.problems.begin(), run.problems.end());
  run.problems = std::move(problems);
  if (run.other_runs > 0)
    run.problems.push_back(path + ": " + std::to_string(run.other_runs) + " messages of other runs left out (the log " +
                           "holds more than one run; this is run " + std::to_string(run.run_id) + ")");
  return run;
}

}  // namespace hallux::run_log
