#include "hallux/wire_layout.hpp"

namespace hallux {
namespace {

constexpr size_t kInt8 = 1, kInt32 = 4, kInt64 = 8, kDouble = 8, kBoolean = 1;

// footstep_t, nested (no fingerprint): side, position[3], orientation[4],
// swing_height, swing_time, transfer_time.
constexpr size_t kFootstepBytes = kInt8 + 10 * kDouble;

}  // namespace

void walk_layout(WireCursor& c, const robot_state_t&) {
  c.fixed(4, kInt64, "run_id, tick, utime, plan_tick");
  c.fixed(1, kDouble, "tick_period");
  c.string("model_name");
  const int32_t n = c.count("num_joints");
  c.strings(n, "joint_name");
  c.fixed(3 * static_cast<int64_t>(n), kDouble, "q, qd, tau");
  c.fixed(3 + 4 + 3 + 3, kDouble, "the base pose and twist");
  c.fixed(3 + 3, kDouble, "com, com_velocity");
  c.fixed(2 * 6 + 2 * 6, kDouble, "foot_wrench, toe_wrench");
  c.fixed(2 + 2, kBoolean, "foot_contact, toe_contact");
  c.fixed(2, kDouble, "toe_stiffness, toe_damping");
}

void walk_layout(WireCursor& c, const joint_command_t&) {
  c.fixed(3, kInt64, "run_id, tick, utime");
  c.string("source");
  const int32_t n = c.count("num_joints");
  c.strings(n, "joint_name");
  c.fixed(5 * static_cast<int64_t>(n), kDouble, "tau, q_des, qd_des, kp, kd");
  c.fixed(2, kInt8, "knee_state");
}

void walk_layout(WireCursor& c, const walking_plan_t&) {
  c.fixed(3, kInt64, "run_id, tick, utime");
  c.fixed(2 + 2 + 2 + 1 + 1, kDouble, "the ICP and CMP references, com_height_des, omega");
  c.fixed(2, kInt8, "support, swing_side");
  c.fixed(2, kDouble, "swing_phase, transfer_phase");
  c.fixed(1, kInt8, "unloading_side");
  c.fixed(3 + 3 + 3 + 4, kDouble, "the swing target");
  c.fixed(2, kBoolean, "toe_off");
  const int32_t n = c.count("num_footsteps");
  c.fixed(n, kFootstepBytes, "footsteps");
}

void walk_layout(WireCursor& c, const footstep_plan_t&) {
  c.fixed(2, kInt64, "run_id, utime");
  c.fixed(1, kBoolean, "replace");
  const int32_t n = c.count("num_steps");
  c.fixed(n, kFootstepBytes, "steps");
}

void walk_layout(WireCursor& c, const sim_control_t&) {
  c.fixed(2, kInt64, "run_id, utime");
  c.fixed(1, kInt8, "command");
  c.string("body");
  c.fixed(3 + 3 + 1, kDouble, "force, point, duration");
}

void walk_layout(WireCursor& c, const status_t&) {
  c.fixed(3, kInt64, "run_id, utime, tick");
  c.string("process");
  c.fixed(1, kInt8, "level");
  c.string("code");
  c.string("message");
  c.fixed(1, kDouble, "solve_time_us");
  c.fixed(1, kInt32, "deadline_misses");
}

void walk_layout(WireCursor& c, const terrain_t&) {
  c.fixed(2, kInt64, "run_id, utime");
  c.string("source");
  const int32_t n = c.count("num_boxes");
  c.fixed(5 * static_cast<int64_t>(n), kDouble, "box");
}

}  // namespace hallux
