#pragma once
// A synthetic walk log with known answers, written with lcm::LogFile: 4 s at
// 1 kHz, standing, a left step, a right step, a left step, standing.  The
// signals are simple functions of t so the tests can work out the table
// analytically (see synthetic_walk.cpp for the gait's times).
#include <string>

namespace hallux::walk_report::test {

struct SyntheticWalk {
  bool toes = true;       // l_leg_toe/r_leg_toe joints and toe-link contact
  bool knees = true;      // false: the knee joints are missing
  bool states = true;     // false: no ROBOT_STATE at all (STATUS only)
  bool plant_end = true;  // the plant's STATUS "end" at the last tick
  double fall_at = -1.0;  // > 0: STATUS "fell" then the log ends there
  double shift = 0.0;     // added to the knee angle, x 0.1 m to CoM z, x 1000 N to GRF z
                          // (tells two models apart in a figure)
};

// Gait times (s).  Plan: standing until kSwing1, left swing, transfer, right
// swing, transfer, left swing, transfer, standing from kStand.
inline constexpr double kDuration = 4.0;                // ticks 0 .. 3999
inline constexpr double kSwing1 = 0.5, kLand1 = 1.2;    // left
inline constexpr double kSwing2 = 1.45, kLand2 = 2.15;  // right
inline constexpr double kSwing3 = 2.4, kLand3 = 3.1;    // left
inline constexpr double kStand = 3.35;
inline constexpr double kHeelRise = 2.3;  // left heel leaves before the toe-off at kSwing3

// Known signals.
double com_x(double t);       // 0.4 m/s forward
double com_z(double t);       // 1.0 + 0.02 sin(2 pi t)
double left_knee(double t);   // 0.5 + 0.3 sin(2 pi t), 0.1 after 2.5 s
double left_grf_x(double t);  // sole + toe link, N
double left_grf_z(double t);
// Positive work of the actuated joints over [0, t] (toes excluded), J.
double positive_work(double t);
// Knee state of the left leg commanded at t (-1 before the first swing).
int left_knee_state(double t);

// Writes the log; returns its path.
std::string write_synthetic_log(const std::string& path, const SyntheticWalk& walk);

}  // namespace hallux::walk_report::test
