#include "hallux/planner/gait_parameters.hpp"

#include <cmath>
#include <string>

namespace hallux::planner {

const char* side_name(int side) { return side == kLeft ? "left" : "right"; }

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw ConfigError("gait parameter " + what);
}
bool finite(double v) { return std::isfinite(v); }
}  // namespace

void GaitParameters::validate() const {
  require(steps >= 0 && steps <= 1000, "steps = " + std::to_string(steps) + ": must be 0..1000");
  require(finite(step_length) && std::abs(step_length) <= 1.5,
          "step_length = " + std::to_string(step_length) + ": must be within +-1.5 m");
  require(finite(step_width) && step_width >= 0.0 && step_width <= 1.0,
          "step_width = " + std::to_string(step_width) + ": must be 0 (keep the stance) .. 1 m");
  require(finite(swing_height) && swing_height >= 0.0 && swing_height <= 0.5,
          "swing_height = " + std::to_string(swing_height) + ": must be 0..0.5 m");
  for (auto [name, v] : {std::pair<const char*, double>{"swing_time", swing_time},
                         {"transfer_time", transfer_time},
                         {"initial_transfer_time", initial_transfer_time},
                         {"final_transfer_time", final_transfer_time}})
    require(finite(v) && v >= 0.05 && v <= 20.0,
            std::string(name) + " = " + std::to_string(v) + ": must be 0.05..20 s");
  require(finite(touchdown_speed) && touchdown_speed >= 0.0 && touchdown_speed <= 1.0,
          "touchdown_speed = " + std::to_string(touchdown_speed) + ": must be 0 (land at rest) .. 1 m/s");
  require(finite(touchdown_height) && touchdown_height > 0.0 && touchdown_height <= 0.1,
          "touchdown_height = " + std::to_string(touchdown_height) + ": must be in (0, 0.1] m");
  require(first_side == kLeft || first_side == kRight, "first_foot: must be left or right");
  require(preview_steps >= 0 && preview_steps <= 1000, "preview_steps: must be 0 (all steps) .. 1000");
  require(finite(start_delay) && start_delay >= 0.0 && start_delay <= 3600.0, "start_delay: must be 0..3600 s");
  require(finite(com_height) && (com_height == 0.0 || (com_height > 0.2 && com_height < 3.0)),
          "com_height = " + std::to_string(com_height) + ": must be 0 (from the model) or 0.2..3 m");
  require(finite(gravity) && gravity > 0.0, "gravity: must be > 0");
  require(finite(toe_fraction) && toe_fraction > 0.0 && toe_fraction < 0.6, "toe_fraction: must be in (0, 0.6)");
  require(finite(turn_deg) && std::abs(turn_deg) <= 45.0,
          "turn_deg = " + std::to_string(turn_deg) + ": must be within +-45 deg per step");
  require(finite(swing_clearance) && swing_clearance >= 0.0 && swing_clearance <= 0.3,
          "swing_clearance = " + std::to_string(swing_clearance) + ": must be 0..0.3 m");
  require(finite(step_adjust_threshold) && step_adjust_threshold > 0.0 && step_adjust_threshold <= 1.0,
          "step_adjust_threshold = " + std::to_string(step_adjust_threshold) + ": must be in (0, 1] m");
  require(finite(step_adjust_gain) && step_adjust_gain >= 0.0 && step_adjust_gain <= 5.0,
          "step_adjust_gain = " + std::to_string(step_adjust_gain) + ": must be 0..5");
  require(finite(step_adjust_max) && step_adjust_max >= 0.0 && step_adjust_max <= 1.0,
          "step_adjust_max = " + std::to_string(step_adjust_max) + ": must be 0..1 m");
  require(finite(step_adjust_min_width) && step_adjust_min_width >= 0.0 && step_adjust_min_width <= 0.5,
          "step_adjust_min_width = " + std::to_string(step_adjust_min_width) + ": must be 0..0.5 m");
  require(finite(step_adjust_min_time) && step_adjust_min_time >= 0.0 && step_adjust_min_time <= 5.0,
          "step_adjust_min_time = " + std::to_string(step_adjust_min_time) + ": must be 0..5 s");
}

}  // namespace hallux::planner
