#pragma once
// Synthetic walk logs with known contents for the hallux-view tests, and a
// per-process scratch directory.
#include <filesystem>
#include <string>

#include "hallux/model/robot_model.hpp"

namespace hallux::view::test {

inline std::string flat_urdf() { return std::string(HALLUX_SOURCE_DIR) + "/plant/models/atlas_v3_flat.urdf"; }
inline std::string toe_urdf() { return std::string(HALLUX_SOURCE_DIR) + "/plant/models/atlas_v3_toe.urdf"; }

// Removed when the process ends (unless HALLUX_KEEP_TEST_FILES is set).
std::filesystem::path temp_dir(const std::string& name);

struct SyntheticLog {
  double seconds = 1.2;    // states at 1 kHz from t = 0
  bool states = true;      // false: STATUS messages only
  std::string model_name;  // empty: the model's own name
  double speed = 0.3;      // m/s of the pelvis along x
  // The left foot is off the ground in [lift, land): a heel strike at land.
  double lift = 0.3, land = 0.6;
};

// Known signals of the log (the tests compare against them).
double knee_angle(double t);  // both knees, rad
int knee_state(double t);     // commanded for the left knee; right = 3 - left
double footstep_x(double t);  // the plan's first footstep x: 0.5 before 0.5 s, 1.0 after

// Writes ROBOT_STATE (the robot standing with bent knees, moving forward),
// JOINT_COMMAND (knee states) and WALKING_PLAN (desired ICP/CMP, two
// footsteps) every tick; returns `path`.
std::string write_log(const std::string& path, const model::RobotModel& model, const SyntheticLog& spec);

}  // namespace hallux::view::test
