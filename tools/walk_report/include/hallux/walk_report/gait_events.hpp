// Gait events found in a series: heel strikes and toe-offs from the measured
// contact flags, stances, knee state-machine transitions, the walking window
// from the plan.
#pragma once

#include <cstddef>
#include <vector>

#include "hallux/walk_report/walk_series.hpp"

namespace hallux::walk_report {

enum class ContactEdge { HeelStrike, ToeOff };

struct ContactEvent {
  ContactEdge edge;
  std::size_t index;  // first sample of the new contact state
  double t;
};

// Heel strike = rising edge of "foot or toe link in contact" of one foot,
// toe-off = its falling edge.  A contact state that lasts less than
// `min_hold` seconds is chatter (a corner sphere bouncing at touchdown) and
// is merged into its neighbours, so each real touchdown gives one heel strike.
// The initial state (the first one that holds for min_hold) is not an event.
std::vector<ContactEvent> contact_events(const WalkSeries& w, int side, double min_hold);

// Sample range [begin, end).
struct Interval {
  std::size_t begin = 0, end = 0;
};

// Complete stances: a heel strike to the next toe-off.  The stance the run
// starts in has no heel strike and the one it may end in no toe-off; neither
// is included.
std::vector<Interval> complete_stances(const std::vector<ContactEvent>& events);

struct KneeTransition {
  std::size_t index;
  double t;
  int from, to;  // joint_command_t knee_state values
};

// Changes of the commanded knee state of one leg (samples without a command
// are skipped, not treated as a change).
std::vector<KneeTransition> knee_transitions(const WalkSeries& w, int side);

// Name of a knee state: Straighten, Straight, Collapse, Bent, or none.
const char* knee_state_name(int state);

// From the first swing start (plan support left/right single) to the last
// touchdown (single support ending); to the log's end if it never touched down.
// `from_plan` is false when the log has no walking plan: the window is then
// the whole run.
struct WalkingWindow {
  Interval samples;
  bool from_plan = false;
  bool ends_in_swing = false;
  bool has_touchdown = false;
  std::size_t last_touchdown = 0;  // sample where the last single support ended
};
WalkingWindow walking_window(const WalkSeries& w);

}  // namespace hallux::walk_report
