#pragma once
// The wire layout of each hallux message, walked by a WireCursor (see
// wire_cursor.hpp): one function per type, field by field as in its .lcm
// file.  A change to a .lcm file needs the same change here; the round-trip
// test of every type (test/lcmtypes) fails until it is made.

#include "hallux/footstep_plan_t.hpp"
#include "hallux/joint_command_t.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/sim_control_t.hpp"
#include "hallux/status_t.hpp"
#include "hallux/terrain_t.hpp"
#include "hallux/walking_plan_t.hpp"
#include "hallux/wire_cursor.hpp"

namespace hallux {

// The argument only selects the type.
void walk_layout(WireCursor& c, const robot_state_t&);
void walk_layout(WireCursor& c, const joint_command_t&);
void walk_layout(WireCursor& c, const walking_plan_t&);
void walk_layout(WireCursor& c, const footstep_plan_t&);
void walk_layout(WireCursor& c, const sim_control_t&);
void walk_layout(WireCursor& c, const status_t&);
void walk_layout(WireCursor& c, const terrain_t&);

}  // namespace hallux
