// How a run ended, from the processes' STATUS messages and the plan.
#pragma once

#include <string>

#include "hallux/walk_report/gait_events.hpp"
#include "hallux/walk_report/walk_series.hpp"

namespace hallux::walk_report {

enum class Outcome {
  Completed,   // the plant ended cleanly and the plan is back to standing
  Fell,        // STATUS code "fell" (hallux-plant: root below --fall-height)
  Failed,      // another FATAL STATUS (integrator, peer_silent, ...)
  Truncated,   // no STATUS "end" from hallux-plant: the log was cut short
  Unfinished,  // the plant ended cleanly but the plan was still walking
};

struct RunOutcome {
  Outcome kind = Outcome::Completed;
  std::string text;  // one line for the table, e.g. "fell at t=3.352 s"
  double t = 0.0;    // when it happened (s), or the last sample's time
};

const char* to_string(Outcome o);

RunOutcome run_outcome(const WalkSeries& w, const WalkingWindow& window);

}  // namespace hallux::walk_report
