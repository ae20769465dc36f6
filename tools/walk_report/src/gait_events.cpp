#include "hallux/walk_report/gait_events.hpp"

#include <limits>

namespace hallux::walk_report {
namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

struct Run {
  bool value;
  std::size_t begin, end;  // samples [begin, end)
};

bool is_single_support(const Sample& s) { return s.has_plan && (s.support == 1 || s.support == 2); }

}  // namespace

std::vector<ContactEvent> contact_events(const WalkSeries& w, int side, double min_hold) {
  const std::vector<Sample>& s = w.samples;
  std::vector<ContactEvent> events;
  if (s.empty()) return events;
  std::vector<Run> runs;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool c = s[i].in_contact(side);
    if (runs.empty() || runs.back().value != c)
      runs.push_back({c, i, i + 1});
    else
      runs.back().end = i + 1;
  }
  const double dt = s.size() > 1 ? s[1].t - s[0].t : 1e-3;
  auto duration = [&](const Run& r) { return (r.end < s.size() ? s[r.end].t : s.back().t + dt) - s[r.begin].t; };

  // The initial state is the first that holds for min_hold (the plant's very
  // first state, before any contact force, reads "no contact").
  std::size_t first = 0;
  while (first + 1 < runs.size() && duration(runs[first]) < min_hold) ++first;
  // A change counts once the new state has held for min_hold; it is dated at
  // the first sample of the chatter that led to it (first touch, first lift).
  bool current = runs[first].value;
  std::size_t chatter_begin = kNone;
  for (std::size_t r = first + 1; r < runs.size(); ++r) {
    const bool held = duration(runs[r]) >= min_hold;
    if (runs[r].value != current) {
      if (held) {
        const std::size_t i = chatter_begin != kNone ? chatter_begin : runs[r].begin;
        events.push_back({runs[r].value ? ContactEdge::HeelStrike : ContactEdge::ToeOff, i, s[i].t});
        current = runs[r].value;
        chatter_begin = kNone;
      } else if (chatter_begin == kNone) {
        chatter_begin = runs[r].begin;
      }
    } else if (held) {
      chatter_begin = kNone;  // an isolated blip, the old state resumed
    }
  }
  return events;
}

std::vector<Interval> complete_stances(const std::vector<ContactEvent>& events) {
  std::vector<Interval> stances;
  std::size_t strike = kNone;
  for (const ContactEvent& e : events) {
    if (e.edge == ContactEdge::HeelStrike) {
      strike = e.index;
    } else if (strike != kNone) {
      stances.push_back({strike, e.index});
      strike = kNone;
    }
  }
  return stances;
}

std::vector<KneeTransition> knee_transitions(const WalkSeries& w, int side) {
  std::vector<KneeTransition> out;
  bool have_previous = false;
  int previous = 0;
  for (std::size_t i = 0; i < w.samples.size(); ++i) {
    const Sample& s = w.samples[i];
    if (!s.has_command) continue;
    if (have_previous && s.knee_state[side] != previous) out.push_back({i, s.t, previous, s.knee_state[side]});
    previous = s.knee_state[side];
    have_previous = true;
  }
  return out;
}

const char* knee_state_name(int state) {
  switch (state) {
    case 0: return "Straighten";
    case 1: return "Straight";
    case 2: return "Collapse";
    case 3: return "Bent";
    default: return "none";
  }
}

WalkingWindow walking_window(const WalkSeries& w) {
  const std::vector<Sample>& s = w.samples;
  WalkingWindow window;
  window.samples = {0, s.size()};
  std::size_t first_swing = kNone, last_touchdown = kNone, last_single = kNone;
  bool previous_single = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s[i].has_plan) continue;  // a missing plan message is not a change of support
    const bool single = is_single_support(s[i]);
    if (single) {
      if (first_swing == kNone) first_swing = i;
      last_single = i;
    } else if (previous_single) {
      last_touchdown = i;
    }
    previous_single = single;
  }
  if (first_swing == kNone) return window;  // no plan or no step in it
  window.from_plan = true;
  window.has_touchdown = last_touchdown != kNone;
  if (window.has_touchdown) window.last_touchdown = last_touchdown;
  window.ends_in_swing = !window.has_touchdown || last_single > last_touchdown;
  window.samples = {first_swing, window.has_touchdown ? last_touchdown + 1 : s.size()};
  return window;
}

}  // namespace hallux::walk_report
