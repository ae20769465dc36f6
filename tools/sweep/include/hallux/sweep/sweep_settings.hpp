#pragma once
// One walk of a sweep as settings, KEY=VALUE, turned into walk::WalkOptions.
// The keys, looked up in this order:
//
//   toe_stiffness, toe_damping     the plant's toe spring (N m/rad, N m s/rad)
//   friction                       static friction coefficient of the feet
//   push_force                     N on the pelvis (0 = no push), with
//   push_direction                 deg from +x towards +y (0 forward, 90 left; default 0),
//   push_time, push_duration       s (defaults 4.0 and 0.2)
//   step_height                    m, a block (negative: a drop) from step_x on (default 1.25 m)
//   terrain                        a --terrain spec: flat, step:X:H or a file
//   duration, settle_time          s, as hallux-walk's options
//   gait.KEY or a gait key         the planner's keys (step_length, swing_time, turn_deg, ...)
//   controller.KEY or a controller key   the controller's parameters (walking.k_icp, ...)
//
// Every value is checked here, so a sweep with a typo stops before any walk
// runs; SweepError names the key and the value.  A push's direction, time or
// duration without push_force, step_x without step_height, or step_height
// with terrain is an error too (it would change nothing, or be ambiguous).

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hallux/walk/walk_options.hpp"

namespace hallux::sweep {

struct SweepError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Setting = std::pair<std::string, std::string>;  // key, value

// The options of a walk of `model` with `settings` applied in order on top
// of the paper's defaults.  Throws SweepError.
walk::WalkOptions walk_options(const std::string& model, const std::vector<Setting>& settings);

// Throws SweepError for a key none of the lists above has.
void check_key(const std::string& key);

// "KEY=VALUE" -> setting; throws SweepError naming `option` and the text.
Setting parse_setting(const std::string& text, const std::string& option);

}  // namespace hallux::sweep
