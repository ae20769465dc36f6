// One run as per-tick samples: the quantities of the paper's Figs. 4-6 and of
// the comparison table, taken from ROBOT_STATE with the JOINT_COMMAND and
// WALKING_PLAN of the same tick.
#pragma once

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "hallux/run_log/run_log.hpp"

namespace hallux::walk_report {

// A problem with the input that ends the tool; the message names it.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Sample {
  long long tick = 0;
  double t = 0.0;  // s
  double com[3] = {0, 0, 0};
  double pelvis_x = 0.0, pelvis_z = 0.0;
  double knee[2] = {0, 0};           // l_leg_kny, r_leg_kny, rad
  double toe[2] = {kNaN, kNaN};      // l_leg_toe, r_leg_toe angle, rad; NaN without toes
  double toe_tau[2] = {kNaN, kNaN};  // their (spring) torque, N m
  // Ground force on each foot (sole + toe link), world x (forward) and z, N;
  // its centre of pressure along x (world, m), NaN while the foot carries
  // under 20 N.
  double grf_x[2] = {0, 0}, grf_z[2] = {0, 0};
  double cop_x[2] = {kNaN, kNaN};
  bool foot_contact[2] = {false, false};
  bool toe_contact[2] = {false, false};
  bool has_command = false;  // a JOINT_COMMAND of this tick is in the log
  int knee_state[2] = {-1, -1};
  bool has_plan = false;  // a WALKING_PLAN of this tick is in the log
  int support = -1;       // walking_plan_t::support
  bool plan_toe_off[2] = {false, false};
  double positive_power = 0.0;  // sum over actuated joints of max(tau qd, 0), W

  // Foot or toe link on the ground.
  bool in_contact(int side) const { return foot_contact[side] || toe_contact[side]; }
};

struct WalkSeries {
  std::string path;
  std::string model_name;
  bool has_toes = false;
  std::vector<std::string> actuated_joints;  // whose power counts
  bool actuated_from_command = false;        // else: every joint but the toes
  std::vector<Sample> samples;
  std::vector<status_t> statuses;  // of every process, in log order
  long long commands_matched = 0, plans_matched = 0;
};

// Knee joint names the series needs, and the toe joints it uses when present.
inline const char* const kKneeJoint[2] = {"l_leg_kny", "r_leg_kny"};
inline const char* const kToeJoint[2] = {"l_leg_toe", "r_leg_toe"};

// Throws InputError when the log has no states or lacks the knee joints.
WalkSeries make_series(const run_log::RunLog& run);

}  // namespace hallux::walk_report
