#include "hallux/run_follower.hpp"

namespace hallux {

bool RunFollower::accept_state(int64_t run_id) {
  if (run_ == 0 && run_id != 0) run_ = run_id;
  if (run_id != run_) {
    foreign(run_id);
    return false;
  }
  heard_ = true;
  last_heard_ = std::chrono::steady_clock::now();
  return true;
}

bool RunFollower::accept(int64_t run_id, bool zero_is_any) {
  if (run_id == 0) return zero_is_any;
  if (run_ != 0 && run_id == run_) return true;
  if (run_ != 0) foreign(run_id);
  return false;
}

void RunFollower::on_status(const status_t& s) {
  if (s.run_id == run_ && s.process == "hallux-plant" && s.code == "end") ended_ = true;
}

double RunFollower::silent_for() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_heard_).count();
}

void RunFollower::foreign(int64_t run_id) {
  if (foreign_.insert(run_id).second && on_foreign) on_foreign(run_id);
}

std::string other_run_text(int64_t other_run, int64_t own_run) {
  return "another run (" + std::to_string(other_run) + ") is on this bus: its messages are ignored (this process " +
         "follows run " + std::to_string(own_run) +
         "). Two plants share the LCM bus: give each run its own --lcm-url (tools/hallux gives each run a "
         "private network namespace unless --host-bus)";
}

}  // namespace hallux
