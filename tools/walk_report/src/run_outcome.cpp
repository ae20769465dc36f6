#include "hallux/walk_report/run_outcome.hpp"

#include <cstdio>

namespace hallux::walk_report {
namespace {

std::string at_time(const std::string& what, double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " at t=%.3f s", t);
  return what + buf;
}

// Support of the last planned tick (-1 without a plan).
int last_support(const WalkSeries& w) {
  for (auto it = w.samples.rbegin(); it != w.samples.rend(); ++it)
    if (it->has_plan) return it->support;
  return -1;
}

}  // namespace

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::Completed: return "completed";
    case Outcome::Fell: return "fell";
    case Outcome::Failed: return "failed";
    case Outcome::Truncated: return "truncated";
    case Outcome::Unfinished: return "unfinished";
  }
  return "?";
}

RunOutcome run_outcome(const WalkSeries& w, const WalkingWindow& window) {
  RunOutcome out;
  out.t = w.samples.back().t;
  const status_t* fatal = nullptr;
  bool plant_ended = false;
  for (const status_t& s : w.statuses) {
    if (s.code == "fell") {
      out.kind = Outcome::Fell;
      out.t = static_cast<double>(s.utime) * 1e-6;
      out.text = at_time("fell", out.t);
      return out;
    }
    if (s.process == "hallux-plant" && s.code == "end") plant_ended = true;
    if (s.level >= status_t::FATAL && !fatal) fatal = &s;
  }
  if (fatal) {
    out.kind = Outcome::Failed;
    out.t = static_cast<double>(fatal->utime) * 1e-6;
    out.text = at_time("failed (" + fatal->process + " [" + fatal->code + "]: " + fatal->message + ")", out.t);
    return out;
  }
  if (!plant_ended) {
    out.kind = Outcome::Truncated;
    out.text = at_time("log ends without the plant's end-of-run STATUS (cut short?)", out.t);
    return out;
  }
  if (window.from_plan && last_support(w) != 3) {
    out.kind = Outcome::Unfinished;
    out.text = at_time("plan still walking when the run ended", out.t);
    return out;
  }
  out.text = "completed";
  return out;
}

}  // namespace hallux::walk_report
